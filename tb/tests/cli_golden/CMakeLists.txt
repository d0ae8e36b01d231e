# Every command's stdout, stderr, exit code and written files against golden.txt (README.md here).
add_test(NAME cli.golden
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/cli_golden.py
                 --binary $<TARGET_FILE:normgen> --jobs 2)
set_tests_properties(cli.golden PROPERTIES LABELS "integration" TIMEOUT 600
  ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
