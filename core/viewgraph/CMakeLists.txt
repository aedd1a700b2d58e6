# core/viewgraph: global visual servoing over a graph of reference views (thesis chapter 6,
# docs/viewgraph.md): the control criteria of a (current, reference) pair, the learned cost
# model, the graph with its offline costs to the goal and the online switching strategies.
# A controller module: it never links sim or engine.
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(viewgraph SOURCES ${_src}
  PUBLIC_DEPS visnav::vision visnav::servo Eigen3::Eigen
  PRIVATE_DEPS opencv_core opencv_ml opencv_calib3d)
