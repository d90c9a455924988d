cases:
  c:
    description: &a [*a]
