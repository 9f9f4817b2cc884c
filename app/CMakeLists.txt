# The one program, `suffosion`, and its subcommands. No physics here.
add_executable(suffosion main.cpp commands.cpp calibration_commands.cpp hazard_commands.cpp)
suffosion_program_includes(suffosion FOLDERS app USES suffosion_solver suffosion_data suffosion_calibration suffosion_hazard suffosion_reports)
target_link_libraries(suffosion PRIVATE suffosion_warnings CLI11::CLI11)
add_dependencies(suffosion suffosion_version_header)
target_include_directories(suffosion PRIVATE "${PROJECT_BINARY_DIR}/generated")
