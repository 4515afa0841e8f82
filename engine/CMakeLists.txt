# formsim::engine — the scheme and the physics. Box2D, Eigen and the standard library
# only: no GL, no file formats, no I/O.
add_library(formsim_engine STATIC
  src/angle.cpp
  src/formation_state.cpp
  src/random.cpp
  src/graph.cpp
  src/spectrum.cpp
  src/trajectory.cpp
  src/robot_type.cpp
  src/simulation_def.cpp
  src/records.cpp
  src/metrics.cpp
  src/estimator.cpp
  src/estimator_stability.cpp
  src/controller.cpp
  src/feedback_linearisation.cpp
  src/drive_train.cpp
  src/odometry.cpp
  src/communication.cpp
  src/physics_world.cpp
  src/contact_log.cpp
  src/chassis_geometry.cpp
  src/neighbour_grid.cpp
  src/chassis_proximity.cpp
  src/barrier_qp.cpp
  src/safety_filter.cpp
  src/simulation.cpp
  src/simulation_actuation.cpp
  src/simulation_record.cpp
  src/simulation_views.cpp
  src/simulation_collisions.cpp
  src/execution_def.cpp
  src/robot_clock.cpp
  src/robot_clock_step.cpp
  src/message_channel.cpp
  src/motor_model.cpp
  src/robot_parallel.cpp
  src/thread_crew.cpp
  src/scheme_registry.cpp
  src/scheme_step.cpp
  src/schemes/sorensen_ren.cpp
  src/schemes/leader_follower.cpp
  src/schemes/reference_broadcast.cpp
)
if(FORMSIM_QUIET_BOX2D_TIMERS)
  target_sources(formsim_engine PRIVATE src/quiet_box2d_timers.cpp)
  target_compile_definitions(formsim_engine PRIVATE FORMSIM_QUIET_BOX2D_TIMERS=1)
endif()
add_library(formsim::engine ALIAS formsim_engine)
set_target_properties(formsim_engine PROPERTIES EXPORT_NAME engine POSITION_INDEPENDENT_CODE ON
  # With CMAKE_UNITY_BUILD, the whole engine as one source: its small functions (hand
  # point, wheel speeds, the estimator and controller equations) inline into the robot
  # loops that call them.
  UNITY_BUILD_BATCH_SIZE 0)
target_include_directories(formsim_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Box2D is the engine's own business: no public header names a Box2D type.
target_link_libraries(formsim_engine PUBLIC Eigen3::Eigen PRIVATE box2d::box2d TBB::tbb)
# Position-independent (the Python module links it), but no function of the engine is
# ever replaced from outside: GCC may then inline its small functions across the files
# a unity build puts together, as it does without -fPIC.
target_compile_options(formsim_engine PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)

# The engine's private headers (drive train, physics world, communication, estimator and
# controller equations), for the tests and benchmarks in this tree only, as MuJoCo's tests
# include its sources: never installed.
add_library(formsim_engine_internals INTERFACE)
target_include_directories(formsim_engine_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(formsim_engine_internals INTERFACE formsim_engine box2d::box2d)
