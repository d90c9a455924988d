cases:
  c:
    events[99999999999999999999].time: 1
