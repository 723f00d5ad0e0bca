# engine: the DEM solver. Knows nothing of files, the CLI, Qt or design codes.
find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(rampart_engine
  src/error.cpp
  src/random.cpp
  src/params.cpp
  src/particles.cpp
  src/registry.cpp
  src/contact/contact_model.cpp
  src/contact/normal_hertz.cpp
  src/contact/normal_linear.cpp
  src/contact/damping_restitution.cpp
  src/contact/damping_mass_restitution.cpp
  src/contact/damping_none.cpp
  src/contact/tangential_mindlin.cpp
  src/contact/tangential_linear.cpp
  src/contact/tangential_none.cpp
  src/contact/rolling_cdt.cpp
  src/contact/rolling_epsd2.cpp
  src/contact/cohesion_sjkr.cpp
  src/body/air_drag.cpp
  src/body/viscous_drag.cpp
  src/body/local_damping.cpp
  src/neighbors.cpp
  src/contacts.cpp
  src/simulation.cpp
  src/generation.cpp
  src/clump.cpp
)
add_library(rampart::engine ALIAS rampart_engine)
target_include_directories(rampart_engine PUBLIC include)
target_link_libraries(rampart_engine PUBLIC fmt::fmt PRIVATE OpenMP::OpenMP_CXX Eigen3::Eigen)
rampart_configure_target(rampart_engine)
# sqrt of a negative number never happens in the force laws and errno is never read: without
# math-errno, std::sqrt is one instruction and the law loops can be vectorised.
target_compile_options(rampart_engine PRIVATE -fno-math-errno)
