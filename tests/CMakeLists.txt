# One GoogleTest executable per test file; the folder gives the ctest label.
include(GoogleTest)
include(${CMAKE_SOURCE_DIR}/cmake/sanitize.cmake)
function(vibro_add_test_executable src libs)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${libs} GTest::gtest GTest::gtest_main vibro_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE VIBRO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             VIBRO_BINARY="$<TARGET_FILE:vibro>")
  add_dependencies(${name} vibro)
endfunction()
function(vibro_add_test_dir dir label libs)
  file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    vibro_add_test_executable(${src} "${libs}")
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60
                         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endforeach()
endfunction()

# The workflow's LAMMPS cross-check runs these two (config crosscheck.tests, as build/tests/NAME);
# target vibro_crosscheck builds just them. With VIBRO_TESTS=OFF and VIBRO_CROSSCHECK=ON
# (CMakeLists.txt) they are all this folder builds: no ctest, no test discovery.
set(VIBRO_CROSSCHECK_BINARIES lammps_two_body_test lammps_shaken_bed_test)
if(NOT VIBRO_TESTS)
  foreach(name ${VIBRO_CROSSCHECK_BINARIES})
    vibro_add_test_executable(${CMAKE_CURRENT_SOURCE_DIR}/verification/${name}.cpp vibro_dem)
  endforeach()
  add_custom_target(vibro_crosscheck)
  add_dependencies(vibro_crosscheck ${VIBRO_CROSSCHECK_BINARIES})
  return()
endif()

# tests/unit mirrors src/: tests/unit/<layer>/<file>_test.cpp tests src/<layer>/<file>.
# The two-block tests link only the two-block library (it does not need the DEM engine).
vibro_add_test_dir(unit/twoblock unit vibro_twoblock)
foreach(layer core state geometry motion contact neighbor bodies engine io config scenes observe
        run convert)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/unit/${layer})
    vibro_add_test_dir(unit/${layer} unit vibro_dem)
  endif()
endforeach()
vibro_add_test_dir(verification verification vibro_dem)
add_custom_target(vibro_crosscheck)
add_dependencies(vibro_crosscheck ${VIBRO_CROSSCHECK_BINARIES})

# Live LAMMPS reruns: only when lmp is installed.
find_program(LMP_EXECUTABLE lmp)
if(LMP_EXECUTABLE)
  vibro_add_test_dir(lammps lammps vibro_dem)
endif()

# Scripted tests (CLI behaviour, workflow) live in tests/cli and tests/workflow as shell/pytest.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${cli_tests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:vibro>
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli_${name} PROPERTIES LABELS cli)
endforeach()

# The workflow's smoke scale end to end (every figure, the claims table, the report PDF).
add_test(NAME workflow_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/workflow/smoke_run.sh
         $<TARGET_FILE:vibro> WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(workflow_smoke PROPERTIES LABELS "workflow;slow" TIMEOUT 1800)

# Lint (label lint): the layering of src/ (tests/architecture/check_layers.py, docs/architecture.md)
# and a check that a planted upward include is caught; clang-format; no function over 120 lines.
add_test(NAME architecture_layers COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py --src ${CMAKE_SOURCE_DIR}/src)
add_test(NAME architecture_layers_self_test COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py --self-test
         --src ${CMAKE_SOURCE_DIR}/src)
add_test(NAME cpp_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/cpp_format.sh)
add_test(NAME function_size COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/function_size.sh
         ${CMAKE_BINARY_DIR})
set_tests_properties(architecture_layers architecture_layers_self_test cpp_format function_size
                     PROPERTIES LABELS lint)
set_tests_properties(function_size PROPERTIES TIMEOUT 1200)

# The fuzzer (tests/fuzz/fuzz.py, docs/robustness.md): mutated configs, CSVs, packings,
# checkpoints and HDF5 files through every subcommand. `fuzz` (1000 cases, a few minutes on 2
# cores) runs in CI; `fuzz-long` (20000 cases) only with VIBRO_FUZZ_LONG=1 (else skipped).
# Under VIBRO_SANITIZE no address-space limit (ASan reserves terabytes) and a longer timeout.
set(vibro_fuzz_limits --memory-mib 4096)
set(vibro_fuzz_timeout 1200)
if(VIBRO_SANITIZE)
  set(vibro_fuzz_limits --memory-mib 0 --timeout 120)
  set(vibro_fuzz_timeout 3600)
endif()
add_test(NAME fuzz COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.py
         --vibro $<TARGET_FILE:vibro> --cases 1000 --jobs 2 --seed 12 ${vibro_fuzz_limits})
set_tests_properties(fuzz PROPERTIES LABELS fuzz TIMEOUT ${vibro_fuzz_timeout})
add_test(NAME fuzz_long COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.py
         --vibro $<TARGET_FILE:vibro> --cases 20000 --jobs 2 --seed 1012 ${vibro_fuzz_limits}
         --skip-unless-env VIBRO_FUZZ_LONG)
set_tests_properties(fuzz_long PROPERTIES LABELS fuzz-long TIMEOUT 7200 SKIP_RETURN_CODE 77)

# The command blocks of README.md, workflow/README.md and docs/*.md (tests/workflow/doc_commands.py).
add_test(NAME doc_commands COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/workflow/doc_commands.py
         $<TARGET_FILE:vibro> WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(doc_commands PROPERTIES LABELS "docs;workflow" TIMEOUT 1200)

# SLURM for real (tests/slurm/slurm_smoke.sh): a private cluster on this machine, the smoke
# scale submitted through workflow/profiles/slurm. Label slurm; tools/test.sh (CI) leaves it out.
add_test(NAME slurm_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_smoke.sh
         $<TARGET_FILE:vibro> WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_smoke PROPERTIES LABELS "slurm" TIMEOUT 3600 RUN_SERIAL TRUE)

# Python lint (tests/lint/python_lint.sh): flake8 (.flake8) on workflow/, tests/ and tools/, and
# `snakemake --lint` with the accepted kinds of message in tests/lint/snakemake_lint_accepted.txt.
add_test(NAME python_lint COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/python_lint.sh
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(python_lint PROPERTIES LABELS lint TIMEOUT 300)
