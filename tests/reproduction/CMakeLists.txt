# The seed paper's claims, asserted with numbers measured from graphs/paper/*.yaml
# (docs/reproduction.md). Added by tests/CMakeLists.txt when MVDC_SIMULATOR.
mvdc_add_test(reproduction_tests SOURCES paper_claims_test.cc LIBS mvdc_runner)
