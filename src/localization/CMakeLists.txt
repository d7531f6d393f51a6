# Robot side: the particle filter (paper §3). Never links world/sim/eval.
meander_add_module(localization
  SOURCES particle_cloud.cpp odometry_model.cpp homing_correction.cpp range_correction.cpp map_range_correction.cpp
          resampling.cpp particle_filter.cpp wheel_calibration.cpp
  PUBLIC_DEPS meander::core)
# No errno from sqrt/exp in the inner loops: lets the compiler vectorise them (results unchanged).
# No FMA contraction: the homing kernel's AVX2 clone, the baseline and a MEANDER_NATIVE build
# then give bit-identical weights (checked), so runs reproduce across machines.
target_compile_options(meander_localization PRIVATE -fno-math-errno -ffp-contract=off)
