# OUT/report.html of `sinew calibrate` (report/src/calibration_report*): a small real run
# (BICshort + TRIlat, 8 calibration / 6 validation configurations, 4 starts, noisy
# targets, --compare-gradients 2), then check_report.py checks the page offline in
# headless Chromium (scripts/check_page.py), moment_arms.csv against
# calibration.json, `sinew report DIR` byte-identical regeneration, the fallbacks
# without the CSVs, and a malformed CSV.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND TARGET sinew)
  set(_arm26 ${PROJECT_SOURCE_DIR}/data/arm26/arm26.osim)
  set(_t ${CMAKE_CURRENT_BINARY_DIR}/targets)
  set(_r ${CMAKE_CURRENT_BINARY_DIR}/run)
  add_test(NAME calibration_report.targets
           COMMAND sinew calibrate --model ${_arm26} --make-targets 8,6 --out ${_t})
  set_tests_properties(calibration_report.targets PROPERTIES FIXTURES_SETUP calib_report_targets TIMEOUT 60)
  add_test(NAME calibration_report.run
           COMMAND sinew calibrate --model ${_arm26} --muscle BICshort,TRIlat
                   --motion ${_t}/calibration_q.mot
                   --moment-arms ${_t}/calibration_MuscleAnalysis_MomentArm_r_shoulder_elev.sto
                                 ${_t}/calibration_MuscleAnalysis_MomentArm_r_elbow_flex.sto
                   --validate ${_t}/validation_q.mot ${_t}/validation_MuscleAnalysis_MomentArm_r_shoulder_elev.sto
                              ${_t}/validation_MuscleAnalysis_MomentArm_r_elbow_flex.sto
                   --starts 4 --jobs 2 --noise 0.2,2 --compare-gradients 2 --out ${_r})
  set_tests_properties(calibration_report.run PROPERTIES FIXTURES_REQUIRED calib_report_targets
                       FIXTURES_SETUP calib_report_run TIMEOUT 120)
  add_test(NAME calibration_report.page
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py $<TARGET_FILE:sinew>
                   ${PROJECT_SOURCE_DIR}/scripts/check_page.py ${_r} ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(calibration_report.page PROPERTIES FIXTURES_REQUIRED calib_report_run TIMEOUT 180)
  # --method ngv writes calibration.json ("method": "ngv") and cost_history.csv (extra "method" column) but
  # no moment_arms.csv: `sinew report` draws the page from them (no moment-arm charts, no max bars).
  set(_n ${CMAKE_CURRENT_BINARY_DIR}/run_ngv)
  add_test(NAME calibration_report.ngv_run
           COMMAND sinew calibrate --method ngv --model ${_arm26} --muscle BICshort,TRIlat
                   --motion ${_t}/calibration_q.mot
                   --moment-arms ${_t}/calibration_MuscleAnalysis_MomentArm_r_shoulder_elev.sto
                                 ${_t}/calibration_MuscleAnalysis_MomentArm_r_elbow_flex.sto
                   --validate ${_t}/validation_q.mot ${_t}/validation_MuscleAnalysis_MomentArm_r_shoulder_elev.sto
                              ${_t}/validation_MuscleAnalysis_MomentArm_r_elbow_flex.sto
                   --starts 2 --jobs 2 --compare-gradients 1 --out ${_n})
  set_tests_properties(calibration_report.ngv_run PROPERTIES FIXTURES_REQUIRED calib_report_targets
                       FIXTURES_SETUP calib_report_ngv TIMEOUT 120)
  add_test(NAME calibration_report.ngv_report COMMAND sinew report ${_n})
  set_tests_properties(calibration_report.ngv_report PROPERTIES FIXTURES_REQUIRED calib_report_ngv
                       FIXTURES_SETUP calib_report_ngv_page PASS_REGULAR_EXPRESSION "wrote .*run_ngv/report.html")
  # 2 muscles x (2 compare charts with 1 start x 4 variants + 1 best-run chart); 1 validation bar chart (model,
  # engine); Table I: NGV model + engine rows; 8 comparison rows.
  add_test(NAME calibration_report.ngv_page
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_page.py ${_n}/report.html
                   --expect muscles=2 --expect cost_iteration_series=4 --expect cost_best_charts=2
                   --expect momentarm_charts=0 --expect validation_mean_charts=1 --expect validation_mean_series=2
                   --expect validation_max_charts=0 --expect table1_rows=2 --expect comparison_rows=8)
  set_tests_properties(calibration_report.ngv_page PROPERTIES FIXTURES_REQUIRED calib_report_ngv_page TIMEOUT 120)
  sinew_test_timeout(_run_timeout 120)  # the sanitizer build: NGV calibration timed out at 121 s
  set_tests_properties(calibration_report.run calibration_report.ngv_run PROPERTIES TIMEOUT ${_run_timeout})
endif()
