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

# The studies that run scenarios (they need the simulator, so they are mvdc_runner's): the sweep
# and its Monte Carlo draws and pass rates, shard metadata and mvdc merge, ordered jobs.
if(MVDC_SIMULATOR)
  target_sources(mvdc_runner PRIVATE
    distribution.cc
    merge.cc
    ordered_jobs.cc
    pass_rate.cc
    shard_file.cc
    study_kind.cc
    sweep.cc
    sweep_plan.cc
  )
endif()
