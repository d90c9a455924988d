target_sources(mvdc_core PRIVATE damping.cc impedance.cc target.cc virtual_dynamics.cc)
