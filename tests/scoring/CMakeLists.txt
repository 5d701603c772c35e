lander_add_test(scoring_test LABEL perception
  SOURCES
    detection_score_test.cc
    safety_grid_test.cc
    seen_mask_test.cc
  DEPS lander::scoring lander::test_support opencv_imgproc)

# both detectors flown over the world presets on rendered ground-truth depth: prints the
# precision / recall table (ctest -R DetectorPresets -V)
lander_add_test(detector_presets_test LABEL perception
  SOURCES detector_presets_test.cc
  DEPS lander::scoring lander::test_support)
