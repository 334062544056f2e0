# include()d by the tests that drive headless Chromium: CHROMIUM is its path,
# or the test prints the GLINT_SKIP line its SKIP_REGULAR_EXPRESSION reads and
# sets chromium_missing, so the caller can return().
find_program(CHROMIUM NAMES chromium chromium-browser)
set(chromium_missing FALSE)
if(NOT CHROMIUM)
  message("GLINT_SKIP: no chromium on PATH (scripts/install-deps.sh installs it)")
  set(chromium_missing TRUE)
endif()
