include(GoogleTest)
# One test executable per *_test.cc, in tests/<library>/ mirroring the source tree.
set(SDHCAL_SHARED_DATA ${CMAKE_SOURCE_DIR}/../shared/data)

# Compile time is most of CI's (two full builds, Release and sanitizers), and the test files are
# over half of each. So the tests share one precompiled header of the heavy headers they include
# (GoogleTest, nlohmann-json, the standard library), and the test files themselves are compiled
# at -O1 in Release and -O0 under the sanitizers (which halves their instrumented compile time;
# -O0 keeps every check): the code they test is the libraries', built as the build type says.
if(SDHCAL_SANITIZE)
  set(SDHCAL_TEST_OPTIMIZATION -O0)
else()
  set(SDHCAL_TEST_OPTIMIZATION -O1)
endif()
function(sdhcal_test_settings target)
  target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main)
  foreach(lib core io reco sim fit calib analysis plot report app)
    if(TARGET ${lib})
      target_link_libraries(${target} PRIVATE ${lib})
    endif()
  endforeach()
  target_compile_definitions(${target} PRIVATE
    SDHCAL_BINARY="$<TARGET_FILE:sdhcal>"
    SDHCAL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SDHCAL_SHARED_DATA="${SDHCAL_SHARED_DATA}")
  # After the build type's -O3 (and the sanitizers' -O1), so it wins; -Winvalid-pch makes a
  # header that cannot be used (other flags than it was built with) an error under -Werror
  # instead of a slow build.
  target_compile_options(${target} PRIVATE ${SDHCAL_TEST_OPTIMIZATION} -Winvalid-pch)
  # GCC 12 at -O1 gives false -Warray-bounds / -Wstringop-overflow / -Wrestrict for plain
  # std::string concatenation (inlined libstdc++ memcpy), and whether it fires depends on the
  # length of a path compiled in (SDHCAL_SOURCE_DIR): CI failed at /check/work/main on a line
  # that builds cleanly at /work/main. The libraries keep these warnings at their own -O3.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow
                                             -Wno-restrict)
  endif()
endfunction()

add_library(sdhcal_test_pch OBJECT pch.cc)
sdhcal_test_settings(sdhcal_test_pch)
target_precompile_headers(sdhcal_test_pch PRIVATE
  <gtest/gtest.h> <nlohmann/json.hpp>
  <algorithm> <cmath> <cstdint> <cstdio> <cstring> <filesystem> <fstream> <functional>
  <map> <random> <set> <sstream> <stdexcept> <string> <vector>)

foreach(dir core io reco sim fit calib analysis plot report app tools robustness)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    set(target ${dir}_${name})
    add_executable(${target} ${src})
    sdhcal_test_settings(${target})
    target_precompile_headers(${target} REUSE_FROM sdhcal_test_pch)
    add_dependencies(${target} sdhcal)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  endforeach()
endforeach()

# Docs are tests (tests/docs/run_docs.py, docs/DOCS_TESTS.md): one CTest test per markdown file
# (docs.README, docs.CALIBRATION, ...) runs the file's sh blocks against this build's sdhcal in
# a scratch folder under docs-tests/. Not under the sanitizers: these tests check the docs, and
# the instrumented suite already runs every command path they use.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT SDHCAL_SANITIZE)
  file(GLOB sdhcal_docs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/README.md
                                          ${CMAKE_SOURCE_DIR}/docs/*.md)
  foreach(doc ${sdhcal_docs})
    get_filename_component(doc_name ${doc} NAME_WE)
    add_test(NAME docs.${doc_name}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_docs.py
                     --source=${CMAKE_SOURCE_DIR} --build=${CMAKE_BINARY_DIR}
                     --shared=${SDHCAL_SHARED_DATA}/.. ${doc})
    set_tests_properties(docs.${doc_name} PROPERTIES TIMEOUT 600 LABELS docs)
  endforeach()
  # The harness itself: a failing command is reported with its file, lines and stderr, and the
  # conventions (tagged blocks, build/sdhcal) are enforced.
  foreach(fixture failing lint)
    add_test(NAME docs.harness_${fixture}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_docs.py
                     --source=${CMAKE_SOURCE_DIR} --build=${CMAKE_BINARY_DIR}
                     --shared=${SDHCAL_SHARED_DATA}/..
                     ${CMAKE_CURRENT_SOURCE_DIR}/docs/fixtures/${fixture}.md)
  endforeach()
  set_tests_properties(docs.harness_failing PROPERTIES LABELS docs TIMEOUT 60
    PASS_REGULAR_EXPRESSION "FAILED: [^\n]*failing.md:6 [(]the block at line 3[)]: exit code 1\n  command: [$]B reco --input=no_such_file.h5[^\n]*\n  its stderr:\n    sdhcal reco: error: no_such_file.h5")
  set_tests_properties(docs.harness_lint PROPERTIES LABELS docs TIMEOUT 60
    PASS_REGULAR_EXPRESSION "lint.md:3: a code block without an info string.*lint.md:8: a bare `sdhcal` command.*lint.md:11: a bare `sdhcal` command in inline code.*3 problem")
  # The browser tests (tests/browser/, issue 34): the demo's pages, a small campaign's and the
  # committed reports of docs/img/, opened in headless Chromium and checked through the DOM
  # (texts inside their figure and apart, legends and notes off the data, data inside the
  # frames, images and links resolving). Skipped (exit 77) without /usr/bin/chromium.
  foreach(what demo campaign docs_img)
    add_test(NAME browser.${what}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/browser_test.py
                     --what=${what} --build=${CMAKE_BINARY_DIR} --source=${CMAKE_SOURCE_DIR})
    set_tests_properties(browser.${what} PROPERTIES LABELS browser TIMEOUT 900
                                                   SKIP_RETURN_CODE 77)
  endforeach()
  # The checks themselves: a figure and a page with one of each problem, each found once.
  add_test(NAME browser.harness
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_pages.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/browser/fixtures)
  set_tests_properties(browser.harness PROPERTIES LABELS browser TIMEOUT 120
    SKIP_REGULAR_EXPRESSION "Chromium not found"
    PASS_REGULAR_EXPRESSION "2 pages and SVG files, 1 figures.* 1  data leaves its frame[^\n]*\n *1  image does not load\n *1  legend covers data\n *1  link does not resolve\n *1  link fragment missing\n *1  markers hide each other\n *1  table cell wraps\n *1  text covers data\n *1  text outside its SVG\n *1  texts overlap\ncheck_pages: FAILED, 10 problems")
elseif(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the docs tests (tests/docs/run_docs.py) are not registered")
endif()
