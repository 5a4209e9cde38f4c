# cmake -P consumer_test.cmake, from tests/package/CMakeLists.txt: the package as a consumer
# meets it. Installs BUILD_DIR into WORK_DIR/prefix, checks what was installed, builds
# examples/ and tests/package/fold against it as separate projects, runs them, and builds one
# example through pkg-config alone.
# In: BUILD_DIR SOURCE_DIR WORK_DIR CXX GENERATOR BUILD_TYPE CONFIG (CONFIG may be empty).
cmake_minimum_required(VERSION 3.25)

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# run(OUT var COMMAND ...): runs, fails the test with the output unless the exit code is 0.
function(run)
  cmake_parse_arguments(R "" "OUT" "COMMAND" ${ARGN})
  execute_process(COMMAND ${R_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(JOIN R_COMMAND " " cmd)
    message(FATAL_ERROR "failed (exit ${rc}): ${cmd}\n${out}\n${err}")
  endif()
  if(R_OUT)
    set(${R_OUT} "${out}" PARENT_SCOPE)
  endif()
endfunction()

function(expect text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: no match for '${regex}' in:\n${text}")
  endif()
endfunction()

function(fail_if text regex what)
  if(text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: '${CMAKE_MATCH_0}' (matches '${regex}')")
  endif()
endfunction()

# --- install ---------------------------------------------------------------------------------
set(config_args "")
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
# --strip: the program's debug information alone is half a gigabyte in RelWithDebInfo.
run(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} ${config_args} --strip)

# --- what was installed ----------------------------------------------------------------------
# Headers: include/skateproof/<layer>/[sub/]*.hpp only, and the program's cli/ is not API.
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*)
list(LENGTH headers n_headers)
if(n_headers EQUAL 0)
  message(FATAL_ERROR "no headers under ${prefix}/include")
endif()
foreach(h IN LISTS headers)
  if(NOT h MATCHES "^skateproof/[a-z_]+/([a-z_]+/)*[a-z0-9_]+\\.hpp$"
     OR h MATCHES "^skateproof/cli/")
    message(FATAL_ERROR "unexpected installed header: include/${h}")
  endif()
  file(READ ${prefix}/include/${h} text)
  # The generated Coq prelude stays in the build tree, private to coq/export.cpp.
  fail_if("${text}" "skateproof_v\\.inc" "include/${h} includes a generated file")
  # Every project include resolves inside the installed tree.
  string(REGEX MATCHALL "#include \"[^\"]+\"" incs "${text}")
  foreach(inc IN LISTS incs)
    string(REGEX REPLACE "#include \"([^\"]+)\"" "\\1" inc "${inc}")
    if(NOT EXISTS ${prefix}/include/${inc})
      message(FATAL_ERROR "include/${h} includes \"${inc}\", which is not installed")
    endif()
  endforeach()
endforeach()

# Exported targets: paths only relative to the package (${_IMPORT_PREFIX}), dependencies only
# by target name; nothing from the build machine's tree or its library locations.
set(cmakedir "")
file(GLOB_RECURSE configs ${prefix}/*/skateproofConfig.cmake)
list(GET configs 0 config)
get_filename_component(cmakedir ${config} DIRECTORY)
foreach(f skateproofConfigVersion.cmake FindArb.cmake skateproofTargets.cmake)
  if(NOT EXISTS ${cmakedir}/${f})
    message(FATAL_ERROR "not installed: ${cmakedir}/${f}")
  endif()
endforeach()
file(GLOB targets ${cmakedir}/skateproofTargets*.cmake)
foreach(f IN LISTS targets)
  file(READ ${f} text)
  # ';' separates a property's items; made ',' so that CMake does not split the text on it.
  string(REPLACE ";" "," text "${text}")
  string(REGEX REPLACE "(^|\n)#[^\n]*" "" text "${text}")
  fail_if("${text}" "${BUILD_DIR}|${SOURCE_DIR}" "${f} names the build machine's tree")
  fail_if("${text}" "[\", ]/[^\", \n]+" "${f} has an absolute path")
  fail_if("${text}" "[\", ][^$\", \n][^\", \n]*\\.(a|so|so\\.[0-9.]+)[\", \n]"
          "${f} names a library file")
  # Link items are targets the config finds again: namespaced, or CGAL's own target name
  # (CGAL::CGAL is an alias of it, and an export records the aliased name).
  string(REGEX MATCHALL "INTERFACE_LINK_LIBRARIES \"[^\"]*\"" props "${text}")
  foreach(prop IN LISTS props)
    string(REGEX REPLACE "^INTERFACE_LINK_LIBRARIES \"(.*)\"$" "\\1" prop "${prop}")
    string(REGEX REPLACE "\\\\?\\$<LINK_ONLY:([^>]*)>" "\\1" prop "${prop}")
    string(REPLACE "," ";" items "${prop}")
    foreach(item IN LISTS items)
      if(NOT item MATCHES "::" AND NOT item STREQUAL "CGAL")
        message(FATAL_ERROR "${f}: link item '${item}' is not a target")
      endif()
    endforeach()
  endforeach()
endforeach()

# pkg-config file: relocatable, with the soundness flags.
file(GLOB_RECURSE pcs ${prefix}/*/pkgconfig/skateproof.pc)
list(LENGTH pcs n_pc)
if(NOT n_pc EQUAL 1)
  message(FATAL_ERROR "expected one skateproof.pc under ${prefix}, found: ${pcs}")
endif()
file(READ ${pcs} pc)
expect("${pc}" "(^|\n)prefix=\\\${pcfiledir}/" "skateproof.pc: prefix relative to the file")
expect("${pc}" "\nCflags:[^\n]* -frounding-math" "skateproof.pc: -frounding-math in Cflags")
expect("${pc}" "\nCflags:[^\n]* -ffp-contract=off" "skateproof.pc: -ffp-contract=off in Cflags")

# --- examples/ as a separate project ---------------------------------------------------------
# Only the prefix is given: neither the source tree nor the build tree (no package registry).
set(consumer_args -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    -DCMAKE_COMPILE_WARNING_AS_ERROR=ON)
run(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples -B ${WORK_DIR}/examples ${consumer_args})
file(STRINGS ${WORK_DIR}/examples/CMakeCache.txt found_dir REGEX "^skateproof_DIR:")
expect("${found_dir}" "=${cmakedir}$" "examples found another skateproof")
run(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/examples --parallel 2)

# The flags reach the consumer's own translation units through skateproof::scalar.
file(READ ${WORK_DIR}/examples/compile_commands.json commands)
foreach(src certify_params control_at_state)
  string(REGEX MATCH "\"command\": \"[^\"]*${src}\\.cpp\"" cmd "${commands}")
  expect("${cmd}" "-ffp-contract=off" "${src}.cpp compile line")
  expect("${cmd}" "-frounding-math|-ffp-model=strict" "${src}.cpp compile line")
endforeach()

set(bin ${WORK_DIR}/examples)
run(OUT out COMMAND ${bin}/certify_params ${SOURCE_DIR}/data/params/paper-section5.toml)
message(STATUS "certify_params:\n${out}")
expect("${out}" "\nverdict: certified\n" "certify_params")
expect("${out}" "\nmargin: \\|det H_g_bar\\| >= 0\\.00[0-9]+\n" "certify_params")

run(OUT out COMMAND ${bin}/control_at_state
    ${SOURCE_DIR}/data/scenarios/paper-section5-nominal.toml)
message(STATUS "control_at_state:\n${out}")
expect("${out}" "\n\\(u1, u2, beta_dot\\) = \\([^\n]+\\), saturation gain 1\n" "control_at_state")
expect("${out}" "\ntau_psi = [^\n]+, phi_dot = " "control_at_state")
fail_if("${out}" "nan|inf" "control_at_state")

run(OUT out COMMAND ${bin}/verify_certificate
    ${SOURCE_DIR}/proofs/certificates/paper-section5.cert
    ${SOURCE_DIR}/data/params/paper-section5.toml)
message(STATUS "verify_certificate:\n${out}")
expect("${out}" "\nvalid: [1-9][0-9]* cases, [1-9][0-9]* boxes" "verify_certificate")
expect("${out}" "\nmargin: \\|det H_g_bar\\| >= 0\\.00[0-9]+ on the whole domain\n"
       "verify_certificate")

# --- the fold test in the consumer configuration ---------------------------------------------
run(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/fold -B ${WORK_DIR}/fold
    ${consumer_args} -DSKATEPROOF_TESTS_DIR=${SOURCE_DIR}/tests)
run(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/fold --parallel 2)
run(OUT out COMMAND ${WORK_DIR}/fold/interval_fold_test)
message(STATUS "interval_fold_test (package flags): ${out}")
run(OUT out COMMAND ${WORK_DIR}/fold/interval_fold_without_flags)
message(STATUS "interval_fold_without_flags (-fno-rounding-math): ${out}")

# --- pkg-config alone ------------------------------------------------------------------------
find_program(PKG_CONFIG pkg-config)
if(PKG_CONFIG)
  get_filename_component(pcdir ${pcs} DIRECTORY)
  set(ENV{PKG_CONFIG_PATH} "${pcdir}")
  run(OUT cflags COMMAND ${PKG_CONFIG} --cflags skateproof)
  run(OUT libs COMMAND ${PKG_CONFIG} --libs skateproof)
  separate_arguments(cflags UNIX_COMMAND "${cflags}")
  separate_arguments(libs UNIX_COMMAND "${libs}")
  run(COMMAND ${CXX} -std=c++20 -O2 -Wall -Wextra -Werror ${cflags}
      ${SOURCE_DIR}/examples/certify_params.cpp -o ${WORK_DIR}/certify_params_pc ${libs})
  run(OUT out COMMAND ${WORK_DIR}/certify_params_pc ${SOURCE_DIR}/data/params/paper-section5.toml)
  expect("${out}" "\nverdict: certified\n" "certify_params built with pkg-config")
  message(STATUS "pkg-config --cflags: ${cflags}")
else()
  message(STATUS "pkg-config not found: the .pc file was only read")
endif()

# About 2 GB (archives and programs with debug information): kept only when something failed.
file(REMOVE_RECURSE ${WORK_DIR})
