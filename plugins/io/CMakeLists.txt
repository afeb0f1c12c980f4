vp_plugin(io
  SOURCES plugin.cpp image_folder.cpp image_file.cpp json_lines.cpp image_writer.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
