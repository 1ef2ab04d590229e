# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_validate test_scene.cpp test_validator.cpp test_validate_cli.cpp hand_plan.cpp)
add_dependencies(test_validate sast_cli)
