# sim: core + Bullet only. Headless and deterministic: no SDL, GL, ImGui, assimp, files or clocks.
add_library(redline_sim STATIC
  driver_input.cpp
  simulation.cpp
  aero/aero.cpp
  engine/torque_curve.cpp
  engine/classic_engine.cpp
  engine/engine.cpp
  driveline/differential.cpp
  driveline/driveline.cpp
  driveline/auto_clutch.cpp
  suspension/suspension.cpp
  assists/abs.cpp
  assists/traction_control.cpp
  assists/stability_control.cpp
  tire/brush_tire.cpp
  tire/tire_slip.cpp
  gearbox/gearbox.cpp
  gearbox/reverse_rule.cpp
  tire/friction_step.cpp
  drivers/path_steering.cpp
  vehicle/vehicle_model.cpp
  vehicle/vehicle_state.cpp
  vehicle/body_motion.cpp
  vehicle/vehicle_factory.cpp
  vehicle/raycast_geometry.cpp
  vehicle/chassis_body.cpp
  vehicle/raycast_chassis.cpp
  vehicle/sim_vehicle.cpp
  vehicle/classic_vehicle.cpp
  world/physics_world.cpp
  world/internal_edges.cpp
  world/proving_ground.cpp
  world/triangle_mesh.cpp
  world/region_cached_mesh_shape.cpp
  world/heightfield.cpp
  track/spline.cpp
  track/centerline.cpp
  track/track_progress.cpp
  track/track.cpp
  ai/racing_line.cpp
  ai/car_limits.cpp
  ai/speed_profile.cpp
  ai/ai_driver.cpp
  ai/line_position.cpp
  ai/line_offset.cpp
  ai/traffic_rules.cpp
  ai/path_steering.cpp
  ai/target_speed.cpp
  ai/pedal_control.cpp
  ai/difficulty.cpp
  race/race.cpp
  race/race_field.cpp
  race/race_control.cpp
  race/timing_points.cpp
  race/field_names.cpp
  race/lap_delta.cpp
  race/lap_trace.cpp
  scenarios/proving_ground_rig.cpp
  scenarios/accel.cpp
  scenarios/topspeed.cpp
  scenarios/brake.cpp
  scenarios/skidpad.cpp
  scenarios/drift.cpp
  scenarios/rollover_meter.cpp
  scenarios/straight_run.cpp
  scenarios/fishhook.cpp
  scenarios/step_steer.cpp
  scenarios/lane_change.cpp
  scenarios/steer_sequence_run.cpp
  scenarios/bench_scene.cpp
)
target_link_libraries(redline_sim PUBLIC redline_core PkgConfig::BULLET)
# Bullet is public: the sim's vehicle headers expose Bullet types to the layers above and tests.
# SYSTEM keeps its headers' warnings out of ours.
target_include_directories(redline_sim SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
redline_layer_headers(redline_sim sim)
redline_warnings(redline_sim)
