# Robot side: local visual homing by min-warping (paper §2). Never links world, sim or eval.
meander_add_module(homing
  SOURCES min_warp_options.cpp scale_plane_stack.cpp min_warp.cpp min_warp_homing.cpp place_signature.cpp shifted_view_distance.cpp
  PUBLIC_DEPS meander::core)
# All implementations must agree to the bit: no fused multiply-add in the J² quantisation.
target_compile_options(meander_homing PRIVATE -ffp-contract=off)
