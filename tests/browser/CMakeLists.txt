# Self-tests of scripts/check_page.py, the headless-Chromium page checker that the
# report (sinew batch) and viewer (sinew view) tests use: it must pass a clean page
# and catch a wrong series count, an uncaught exception and a network fetch.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_check ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_page.py)
set(_dir ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME browser.check_page_good
         COMMAND ${_check} ${_dir}/good.html --expect series=3 --expect title=check_page\ self-test)
add_test(NAME browser.check_page_wrong_count COMMAND ${_check} ${_dir}/good.html --expect series=4)
add_test(NAME browser.check_page_uncaught COMMAND ${_check} ${_dir}/bad_console.html --expect series=3)
add_test(NAME browser.check_page_network COMMAND ${_check} ${_dir}/bad_network.html)
# Each failing case must fail for its own reason (not, say, a missing browser).
set_tests_properties(browser.check_page_wrong_count PROPERTIES
                     PASS_REGULAR_EXPRESSION "FAIL: series = 3, expected 4")
set_tests_properties(browser.check_page_uncaught PROPERTIES
                     PASS_REGULAR_EXPRESSION "FAIL: page error: uncaught: .*notDefinedAnywhere")
set_tests_properties(browser.check_page_network PROPERTIES
                     PASS_REGULAR_EXPRESSION "FAIL: page error: resource: https://cdn.example.invalid")
