# The LaTeX report (paper/): its inputs exist, it builds without undefined references, and the
# checker itself catches a missing input and an undefined reference. All run on temporary copies.
set(_report_check /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py)
add_test(NAME Report.InputsExist COMMAND ${_report_check} inputs ${PROJECT_SOURCE_DIR})
add_test(NAME Report.BuildsWithoutUndefinedReferences COMMAND ${_report_check} build ${PROJECT_SOURCE_DIR})
add_test(NAME Report.CheckerDetectsMissingInputsAndUndefinedReferences
         COMMAND ${_report_check} selftest ${PROJECT_SOURCE_DIR})
set_tests_properties(Report.InputsExist Report.BuildsWithoutUndefinedReferences
                     Report.CheckerDetectsMissingInputsAndUndefinedReferences
                     PROPERTIES TIMEOUT 300 LABELS report)
