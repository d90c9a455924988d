# mvdc_studies: the study engine (the grid of a study's points, the executor that runs its jobs,
# the progress reporter); no Bullet, no simulator: the front ends (run, sweep, stability-map, test,
# design, Python) link it.
add_library(mvdc_studies STATIC
  executor.cc
  grid.cc
  progress.cc
)
target_include_directories(mvdc_studies PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(mvdc_studies PUBLIC Threads::Threads PRIVATE fmt::fmt)
mvdc_set_warnings(mvdc_studies)
