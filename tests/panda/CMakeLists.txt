# The Panda scenarios' claims (graphs/paper/panda_*.yaml, docs/reproduction.md "Panda").
# Added by tests/CMakeLists.txt when MVDC_BUILD_SIM.
mvdc_add_test(panda_claims_test SOURCES panda_claims_test.cc LIBS mvdc_runner)
