# Refine tests (label `model`): the plane fit, which pixels are replaced, support limits, parameter
# validation and the gain on a real Middlebury pair.  csgm_refine_eval is a test-only driver that
# measures the refinement over a dataset folder (docs/refine.md).
add_executable(csgm_refine_eval refine_eval.cpp)
target_include_directories(csgm_refine_eval PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csgm_refine_eval PRIVATE csgm_refine csgm_model opencv_core opencv_imgproc opencv_imgcodecs)

add_executable(csgm_refine_tests test_refine.cpp)
target_include_directories(csgm_refine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csgm_refine_tests PRIVATE csgm_refine csgm_model csgm_test_support opencv_core opencv_imgproc
                      opencv_imgcodecs GTest::gtest GTest::gtest_main)
gtest_discover_tests(csgm_refine_tests PROPERTIES LABELS model DISCOVERY_TIMEOUT 60)

# The acceptance of issue 15 on the shared pairs (label `full`: about a minute of CPU per grid value
# and pair set): leave-one-out cross-validation of the local check over the nine Middlebury pairs;
# no row (pair and mask) more than 0.3 above the pipeline's, v2 mean <= 6.0, 2005/2006 mean at least
# 1.5 below the pipeline's.  Skipped (exit 77) without the datasets.
add_test(NAME RefineEval.CrossValidatedNoRegression
         COMMAND csgm_refine_eval --data ${CSGM_DATASETS_DIR}/middlebury2003@default
                 --data ${CSGM_DATASETS_DIR}/middlebury2006@d128 --refine color --loo "local_radius=0,16"
                 --check --target-mean 0=6.0 --target-gain 1=1.5)
set_tests_properties(RefineEval.CrossValidatedNoRegression PROPERTIES LABELS full SKIP_RETURN_CODE 77 TIMEOUT 1800)
