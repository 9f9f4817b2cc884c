# The one program, `suffosion`, and its subcommands. No physics here.
add_executable(suffosion main.cpp commands.cpp calibration_commands.cpp)
target_link_libraries(suffosion PRIVATE suffosion_solver suffosion_data suffosion_calibration suffosion_reports suffosion_warnings CLI11::CLI11)
target_compile_definitions(suffosion PRIVATE SUFFOSION_VERSION="${SUFFOSION_GIT_VERSION}")
