# Reports: every file a reader opens, Markdown, CSV and plots, from what the layers below return (data/ and
# calibration/ write no reports of their own). Depends on the calibration, the hazard and the data layer (cmake/layers.cmake).
suffosion_module(suffosion_reports FOLDER reports
  SOURCES plot.cpp case_table.cpp calibration_report.cpp lab_test_report.cpp sample_report.cpp sinkhole_report.cpp ensemble_report.cpp study_reports.cpp risk_report.cpp atlas_report.cpp
  USES suffosion_calibration suffosion_hazard suffosion_study suffosion_io suffosion_dem)
