# assets: sim + toml++ + assimp + SQLite + pugixml: car configs, track specs, track meshes in and out, data
# paths, the player's records (lap store, replay files), and tracks imported from other formats
# (track_import: TORCS track XML -> a TUMFTM centreline CSV and a spec).
add_library(redline_assets STATIC io/regular_file.cpp toml_table_reader.cpp car_loader.cpp data_paths.cpp
  track_spec.cpp track_builder.cpp road_crossings.cpp crossing_raise.cpp road_controls.cpp tumftm_csv.cpp tumftm_road.cpp mesh_export.cpp mesh_import.cpp centerline_csv.cpp
  xdg_paths.cpp mesh_structure_check.cpp mesh_import_child.cpp road_surface_check.cpp city_generator.cpp city_detail.cpp
  ground_plane.cpp polygon_triangulation.cpp mesh_builder.cpp heightmap.cpp car_mesh.cpp car_body_mesh.cpp car_wheel_mesh.cpp cockpit_mesh.cpp car_model.cpp
  scenery/scenery_layout.cpp scenery/scenery_meshes.cpp
  records/content_hash.cpp records/atomic_write.cpp records/replay_file.cpp records/driver_name.cpp
  records/lap_store.cpp records/ghost_file.cpp track_import/tumftm_import.cpp
  track_import/xml_text.cpp track_import/torcs_units.cpp track_import/torcs_track_xml.cpp
  track_import/torcs_profile.cpp track_import/torcs_segments.cpp track_import/torcs_centreline.cpp
  track_import/torcs_lap_closure.cpp track_import/tumftm_csv_writer.cpp track_import/imported_spec_writer.cpp
  track_import/torcs_import.cpp)
find_package(Threads REQUIRED)  # mesh_import_child reads on a thread with a large stack
target_link_libraries(redline_assets PUBLIC redline_sim PRIVATE Threads::Threads tomlplusplus::tomlplusplus assimp::assimp nlohmann_json::nlohmann_json
  SQLite::SQLite3 pugixml::pugixml)
target_compile_definitions(redline_assets PRIVATE REDLINE_DATA_DIR="${REDLINE_DATA_DIR}")
redline_layer_headers(redline_assets assets)
redline_warnings(redline_assets)
