# Reports (architecture.md): Markdown, CSV and plots. Depends on the calibration and the data layer.
add_library(suffosion_reports STATIC calibration_report.cpp)
target_include_directories(suffosion_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(suffosion_reports PUBLIC suffosion_calibration suffosion_data PRIVATE suffosion_warnings)
