sg_add_test(keyframes_tests
  test_angle_units.cpp
  test_atomic_file.cpp
  test_edit_history.cpp
  test_input_file.cpp
  test_json_document.cpp
  test_json_fields.cpp
  test_key_range_edit.cpp
  test_mirror.cpp
  test_motion_bad_input.cpp
  test_motion_edit.cpp
  test_motion_file.cpp
  test_motion_sample.cpp
  test_motion_validate.cpp
  test_motion_write.cpp
  test_name_suggestion.cpp
  test_partial_keys.cpp
  LIBS sensegraph_keyframes)
