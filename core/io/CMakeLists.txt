suspopt_library(suspopt_io io
  axle_output.cc
  axle_sweep_table.cc
  internal/csv.cc
  csv_table.cc
  curves_output.cc
  internal/forked_child.cc
  internal/gnuplot.cc
  input_file.cc
  interrupt_cleanup.cc
  internal/json_input.cc
  mechanism_file.cc
  mechanism_file_writer.cc
  internal/memory_limit.cc
  output_file.cc
  staged_directory.cc
  suspension_explorer.cc
  internal/suspension_explorer_format.cc
  text_table.cc
  internal/yaml_reader.cc)
target_link_libraries(suspopt_io PUBLIC suspopt_kinematics nlohmann_json::nlohmann_json
                                 PRIVATE yaml-cpp ${SUSPOPT_CSV_LIBRARY})
target_include_directories(suspopt_io PRIVATE ${SUSPOPT_CSV_INCLUDE_DIR})
