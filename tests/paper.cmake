# The paper pipeline (tools/paper) at its reduced `test` size: every scene
# runs, the report and its figures are written, and numbers that the physics
# fixes are checked (tests/check_paper.py).
add_test(NAME paper_pipeline
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_paper.py ${PROJECT_SOURCE_DIR}/tools)
set_tests_properties(paper_pipeline PROPERTIES PROCESSORS 2 TIMEOUT 300
  ENVIRONMENT "GRANWAVE_LMP=${GRANWAVE_LMP}")
