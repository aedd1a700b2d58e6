# core/tuning: derivative-free optimisation for controller gain tuning (thesis sec. 5.3.1):
# CMA-ES (Hansen's (mu/mu_w, lambda) with rank-one and rank-mu updates and cumulative step-size
# control) and its model-assisted variant with pre-selection of offspring by a local quadratic
# surrogate (lambda-CMAES). Pure C++/Eigen; the costs live with their callers.
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(tuning SOURCES ${_src} PUBLIC_DEPS Eigen3::Eigen)
