# Data-driven tests: every case file, every shader of the corpora, and the CLI's
# contract (exit codes, error messages).

set(GLINT_TEST_MESHES "${PROJECT_SOURCE_DIR}/../shared/meshes" CACHE PATH
    "OBJ meshes for the cases that name one (ShaderLabWeb's teapot and sphere)")
set(glint_mesh_args)
if(IS_DIRECTORY "${GLINT_TEST_MESHES}")
  set(glint_mesh_args --meshes "${GLINT_TEST_MESHES}")
else()
  message(STATUS "glint: ${GLINT_TEST_MESHES} not found; OBJ cases will be reported not applicable")
endif()
set(glint_root_args --root "${PROJECT_SOURCE_DIR}")
set(expect_exit ${CMAKE_COMMAND} -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake" --)

set(batch_entry ${CMAKE_COMMAND} -P "${CMAKE_CURRENT_SOURCE_DIR}/batch_entry.cmake")
# glint_entry_line(OUT VERDICT [KEY VALUE]... | -DKEY=VALUE...): one line of a
# fixture's entries file (batch_fixture.cmake), every value a bracket argument
# (taken literally: regexes, paths). -DKEY=VALUE is the form the entries'
# expectations are collected in (as expect_exit.cmake takes them).
function(glint_entry_line out verdict)
  set(line "glint_entry([==[${verdict}]==]")
  set(key "")
  foreach(arg IN LISTS ARGN)
    if(key STREQUAL "" AND arg MATCHES "^-D([A-Z_]+)=(.*)$")
      set(key "${CMAKE_MATCH_1}")
      set(value "${CMAKE_MATCH_2}")
    elseif(key STREQUAL "")
      if(NOT arg MATCHES "^(RESULT|JSON|EXPECT|MATCH|DIAGNOSIS|FAILS|FIT|FIX_FILE|WARNS|WARNS_GIVEN|WORDS_FILE|NO_DIAGNOSIS|NO_FIX|PASSES)$")
        # e.g. a value holding ';', which split it in two: its second half would read as a key
        message(FATAL_ERROR "glint_entry_line: '${arg}' is not a key of expectations.cmake (${verdict})")
      endif()
      set(key "${arg}")
      continue()
    else()
      set(value "${arg}")
    endif()
    if(value MATCHES "]==]")
      message(FATAL_ERROR "an entry's value holds ]==]: ${value}")
    endif()
    string(APPEND line " ${key} [==[${value}]==]")
    set(key "")
  endforeach()
  set(${out} "${line})" PARENT_SCOPE)
endfunction()
# glint_write_if_changed(FILE TEXT): a list or entries file rewritten only when
# it changes, so a reconfigure does not touch what ctest reads.
function(glint_write_if_changed file text)
  file(WRITE "${file}.new" "${text}")
  file(COPY_FILE "${file}.new" "${file}" ONLY_IF_DIFFERENT)
endfunction()
# An entry's test reads the verdict its fixture wrote.
set(entry_verdict sh "${CMAKE_CURRENT_SOURCE_DIR}/entry_verdict.sh")

# One glint process serves many tests: a fixture test per task runs all of its
# cases (or all of its corpus shaders) in one process, the GL work in
# long-lived isolated workers, and one test per case or shader reads what it
# wrote (so a failure still names the case or shader, and costs no start-up).
# A hostile shader ends its own worker, never its neighbours' results.

# 1. Each case: its task's reference shader against the CPU reference, and the
#    CPU reference against the expected image in references/ (as `glint run
#    CASE` exiting 0: the case passes, or is not applicable without its mesh).
file(GLOB_RECURSE glint_case_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/cases/*.toml")
set(case_reports "${CMAKE_CURRENT_BINARY_DIR}/case-reports")
set(case_dirs)
foreach(case_file IN LISTS glint_case_files)
  file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}/cases" "${case_file}")
  string(REGEX REPLACE "\\.toml$" "" name "${rel}")
  string(REGEX REPLACE "/.*" "" dir "${rel}")
  list(APPEND case_dirs "${dir}")
  set(verdict "${case_reports}/verdicts/${name}.verdict")
  glint_entry_line(line "${verdict}" JSON "${case_reports}/${dir}.json" PASSES "${name}")
  string(REPLACE "-" "_" var "${dir}")
  list(APPEND case_entries_${var} "${line}")
  add_test(NAME "case/${name}" COMMAND ${entry_verdict} "${verdict}")
  set_tests_properties("case/${name}" PROPERTIES FIXTURES_REQUIRED "cases-${dir}")
endforeach()
list(REMOVE_DUPLICATES case_dirs)
foreach(dir IN LISTS case_dirs)
  string(REPLACE "-" "_" var "${dir}")
  string(JOIN "\n" entries ${case_entries_${var}})
  set(entries_file "${case_reports}/${dir}.entries.cmake")
  glint_write_if_changed("${entries_file}" "${entries}\n")
  # Exit 1 (a case fails) is that case's test's failure, not the fixture's.
  add_test(NAME "cases-run/${dir}"
           COMMAND ${CMAKE_COMMAND} "-DEXPECT_RUN=0|1" -DREMOVE=${case_reports}/${dir}.json -DENTRIES=${entries_file}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/batch_fixture.cmake" --
                   $<TARGET_FILE:glint> run "${PROJECT_SOURCE_DIR}/cases/${dir}" --json ${case_reports}/${dir}.json
                   ${glint_root_args} ${glint_mesh_args})
  set_tests_properties("cases-run/${dir}" PROPERTIES FIXTURES_SETUP "cases-${dir}")
endforeach()

# 2. Shader corpora: tests/corpus/<task>/{valid,buggy,broken,hostile,unbound}/<name>/shader.{vert,frag},
#    optional args.txt (one extra argument per line). valid must pass (exit 0),
#    buggy must fail (1), broken must be rejected (2), hostile (endless loops,
#    huge allocations) must end as a verdict within its time limit (1), unbound
#    (a texture sampler nothing binds) must be "cannot check" (5), never FAIL.
#    buggy/<name>/diagnosis.txt: the mistake glint must name (where it is
#    unambiguous); fails.txt: cases (one per line) that must fail, e.g. the stiff
#    cases that exercise a mistake only extreme regimes show; fit.txt: lines
#    "PARAM MIN MAX" (ka, kd, ks, shininess): the diagnosis's fitted value over
#    the case's must lie in [MIN, MAX]. match.txt: a regex (its first line) the
#    check's text output must match, e.g. a compile hint of a broken shader
#    (write '.' for ';', which CMake would split the argument at).
#    words.txt (buggy): the `diagnosis:` and `change:` lines the check's text prints, exactly and in order
#    (what a student reads; valid shaders are asserted to get no diagnosis at all).
#    warns.txt: shader warnings, one per line (a part of one of shaders[].warnings); an empty file: no shader
#    warning at all.
#    All of a task's shaders are entries of one `glint batch` (corpus-batch/<task>).
function(json_string out value)
  string(REPLACE "\\" "\\\\" value "${value}")
  string(REPLACE "\"" "\\\"" value "${value}")
  set(${out} "\"${value}\"" PARENT_SCOPE)
endfunction()
set(corpus_results "${CMAKE_CURRENT_BINARY_DIR}/corpus-results")
file(GLOB glint_corpus_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/corpus/*/*/*")
# Each task's corpus runs as several shards, one `glint batch` each
# (corpus-batch/<task>/<k>): one batch of a whole task was the longest test of
# the suite (phong and blinn-phong 100-130 s idle, the repair searches most of
# it), the floor of ctest's wall time at any -j, and the only work left while
# the other core idled. A shader goes to shard (its index in the task mod the
# shard count): the glob is sorted by category, so every shard gets its share
# of the buggy shaders, which cost seconds each (the rest cost ~0.2 s).
set(GLINT_CORPUS_SHARD_ENTRIES 32 CACHE STRING "corpus shaders per corpus-batch shard (a task gets ceil(n / this) shards)")
set(corpus_tasks)
set(corpus_fix_tasks)
foreach(dir IN LISTS glint_corpus_dirs)
  if(IS_DIRECTORY "${dir}")
    file(RELATIVE_PATH rel "${CMAKE_CURRENT_SOURCE_DIR}/corpus" "${dir}")
    string(REGEX REPLACE "/.*" "" task "${rel}")
    string(REPLACE "-" "_" var "${task}")
    if(NOT DEFINED corpus_count_${var})
      set(corpus_count_${var} 0)
      set(corpus_index_${var} 0)
    endif()
    math(EXPR corpus_count_${var} "${corpus_count_${var}} + 1")
  endif()
endforeach()
foreach(dir IN LISTS glint_corpus_dirs)
  if(NOT IS_DIRECTORY "${dir}")
    continue()
  endif()
  file(RELATIVE_PATH rel "${CMAKE_CURRENT_SOURCE_DIR}/corpus" "${dir}")
  string(REPLACE "/" ";" parts "${rel}")
  list(GET parts 0 task)
  list(GET parts 1 category)
  string(REPLACE "-" "_" var "${task}")
  math(EXPR shards_${var} "(${corpus_count_${var}} + ${GLINT_CORPUS_SHARD_ENTRIES} - 1) / ${GLINT_CORPUS_SHARD_ENTRIES}")
  math(EXPR shard "${corpus_index_${var}} % ${shards_${var}} + 1")
  math(EXPR corpus_index_${var} "${corpus_index_${var}} + 1")
  if(category STREQUAL "valid")
    set(code 0)
  elseif(category STREQUAL "buggy")
    set(code 1)
  elseif(category STREQUAL "broken")
    set(code 2)
  elseif(category STREQUAL "hostile")
    set(code 1)
  elseif(category STREQUAL "unbound")
    set(code 5)
  else()
    message(FATAL_ERROR "corpus category must be valid, buggy, broken, hostile or unbound: ${dir}")
  endif()
  set(extra)
  if(EXISTS "${dir}/args.txt")
    file(STRINGS "${dir}/args.txt" extra)
  endif()
  set(expect_args)
  if(EXISTS "${dir}/diagnosis.txt")
    file(STRINGS "${dir}/diagnosis.txt" mistake LIMIT_COUNT 1)
    list(APPEND expect_args "-DDIAGNOSIS=${mistake}")
  endif()
  if(EXISTS "${dir}/fails.txt")
    file(STRINGS "${dir}/fails.txt" must_fail)
    string(REPLACE ";" "," must_fail "${must_fail}")
    list(APPEND expect_args "-DFAILS=${must_fail}")
  endif()
  if(EXISTS "${dir}/fit.txt")
    file(STRINGS "${dir}/fit.txt" fit_lines REGEX "[^ ]")
    set(fit)
    foreach(line IN LISTS fit_lines)
      string(STRIP "${line}" line)
      string(REGEX REPLACE "[ \t]+" ":" bound "${line}")
      if(NOT bound MATCHES "^(ka|kd|ks|shininess):[-+0-9.eE]+:[-+0-9.eE]+$")
        message(FATAL_ERROR "${dir}/fit.txt: '${line}' is not 'PARAM MIN MAX' (PARAM: ka, kd, ks, shininess)")
      endif()
      list(APPEND fit "${bound}")
    endforeach()
    string(REPLACE ";" "," fit "${fit}")
    list(APPEND expect_args "-DFIT=${fit}")
  endif()
  if(EXISTS "${dir}/match.txt")
    file(STRINGS "${dir}/match.txt" must_match LIMIT_COUNT 1)
    if(must_match MATCHES ";")
      message(FATAL_ERROR "${dir}/match.txt: write '.' for ';' (CMake splits arguments at ';')")
    endif()
    list(APPEND expect_args "-DMATCH=${must_match}")
  endif()
  # fix.txt (buggy): the repair search's pinned outcome, `FILE:LINE: BEFORE → AFTER`
  # per change or `none`; the repaired pair is written beside the entry's
  # result and checked again by corpus-fix/<task>/... (exit 0 expected).
  set(fixed_dir "${corpus_results}/${rel}.fixed")
  # Without a pinned fix.txt the search's answer is asserted nowhere: skip it
  # (a failing check's search costs seconds). A valid shader keeps it on and
  # must come back with no search at all (NO_FIX): never a fix for a correct shader.
  if(category STREQUAL "valid")
    list(APPEND expect_args "-DNO_FIX=1")
  elseif(NOT EXISTS "${dir}/fix.txt")
    list(APPEND extra --no-fix)
  endif()
  if(category STREQUAL "buggy" AND EXISTS "${dir}/fix.txt")
    list(APPEND expect_args "-DFIX_FILE=${dir}/fix.txt")
    set(fix_args --task ${task} "${fixed_dir}/shader.vert" "${fixed_dir}/shader.frag" ${extra} --timeout 60 --no-fix
                 ${glint_root_args} ${glint_mesh_args})
    # The default budget counts case renders, not time: the pinned outcome does not depend on the load.
    list(APPEND extra --fix-out "${fixed_dir}")
    file(STRINGS "${dir}/fix.txt" fix_first LIMIT_COUNT 1)
    if(NOT fix_first STREQUAL "none")
      set(fix_json_args)
      foreach(a IN LISTS fix_args)
        json_string(quoted "${a}")
        list(APPEND fix_json_args "${quoted}")
      endforeach()
      string(JOIN ", " fix_json_args ${fix_json_args})
      json_string(quoted_fix_name "${rel}")
      # The repaired pair is written by this shader's shard: its recheck is in the same shard's fix batch.
      set(fix_var "${var}_${shard}")
      list(APPEND corpus_fix_tasks "${task}/${shard}")
      list(APPEND corpus_fix_entries_${fix_var} "{\"name\": ${quoted_fix_name}, \"args\": [${fix_json_args}]}")
      set(fixed_result "${corpus_results}-fixed/${rel}")
      glint_entry_line(line "${fixed_result}.verdict" RESULT "${fixed_result}" EXPECT 0)
      list(APPEND corpus_fix_verdicts_${fix_var} "${line}")
      add_test(NAME "corpus-fix/${rel}" COMMAND ${entry_verdict} "${fixed_result}.verdict" "${fixed_result}.out")
      set_tests_properties("corpus-fix/${rel}" PROPERTIES FIXTURES_REQUIRED "corpus-fix-${task}-${shard}")
    endif()
  endif()
  if(EXISTS "${dir}/warns.txt")
    # One warning per line (no "|" in a line), each a part of one shader warning; none at all when the file has no line.
    file(STRINGS "${dir}/warns.txt" warn_lines REGEX "[^ ]" ENCODING UTF-8)
    # Unquoted: one element per line. (Quoted, the lines stayed ';'-separated, and
    # the ';' split the -DWARNS argument, so only the first line was ever checked.)
    string(JOIN "|" warns ${warn_lines})
    list(APPEND expect_args "-DWARNS=${warns}" "-DWARNS_GIVEN=1")
  endif()
  # words.txt (buggy): the answer's `diagnosis:` and `change:` lines, exactly, in order (issue 19).
  if(EXISTS "${dir}/words.txt")
    list(APPEND expect_args "-DWORDS_FILE=${dir}/words.txt")
  endif()
  # A correct shader gets no diagnosis at all, in the text or the JSON.
  if(category STREQUAL "valid")
    list(APPEND expect_args -DNO_DIAGNOSIS=1)
  endif()
  if(category STREQUAL "unbound")
    list(APPEND expect_args "-DMATCH=verdict: CANNOT CHECK.*cannot check: .*--bind [A-Za-z_]+=1,1,1")
  endif()
  if(category STREQUAL "hostile")
    # The verdict must name what happened, and the harness must come back on its own.
    list(APPEND expect_args "-DMATCH=(TIMEOUT|CRASH|FAIL)")
    list(APPEND extra --timeout 4)
  else()
    # A failing check diagnoses every case; on CI's two loaded cores that can
    # pass the 10 s a student's check gets by default (see docs/performance.md).
    list(APPEND extra --timeout 60)
  endif()
  set(args --task ${task} "${dir}/shader.vert" "${dir}/shader.frag" ${extra} ${glint_root_args} ${glint_mesh_args})
  set(json_args)
  foreach(a IN LISTS args)
    json_string(quoted "${a}")
    list(APPEND json_args "${quoted}")
  endforeach()
  string(JOIN ", " json_args ${json_args})
  json_string(quoted_name "${rel}")
  list(APPEND corpus_tasks "${task}")
  list(APPEND corpus_entries_${var} "{\"name\": ${quoted_name}, \"args\": [${json_args}]}")
  list(APPEND corpus_entries_${var}_${shard} "{\"name\": ${quoted_name}, \"args\": [${json_args}]}")
  set(result "${corpus_results}/${rel}")
  glint_entry_line(line "${result}.verdict" RESULT "${result}" EXPECT ${code} ${expect_args})
  list(APPEND corpus_verdicts_${var}_${shard} "${line}")
  add_test(NAME "corpus/${rel}" COMMAND ${entry_verdict} "${result}.verdict" "${result}.out")
  # Its own shard only: `ctest -R corpus/<task>/<category>/<name>` runs one shard, not the task.
  set_tests_properties("corpus/${rel}" PROPERTIES FIXTURES_REQUIRED "corpus-${task}-${shard}")
endforeach()
# warns.txt's contract can fail: a warning the shader does not get, and "none" for one that gets two.
foreach(contract "outputs-written-first;is read before it is written" "accumulate-uninitialised-outputs;")
  list(GET contract 0 name)
  list(LENGTH contract parts)
  set(want "")
  if(parts GREATER 1)
    list(GET contract 1 want)
  endif()
  add_test(NAME "corpus-contract/warns-${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=0 -DRESULT=${corpus_results}/gouraud/valid/${name} "-DWARNS=${want}"
                   -DWARNS_GIVEN=1 -P "${CMAKE_CURRENT_SOURCE_DIR}/batch_entry.cmake")
  set_tests_properties("corpus-contract/warns-${name}" PROPERTIES FIXTURES_REQUIRED "corpus-gouraud" WILL_FAIL TRUE)
endforeach()
# batch_fixture.cmake's contract can fail too: over a hand-made batch result
# (tests/data/fixture-contract/judged.*, a FAIL diagnosed light-reversed), an
# entry that meets its expectations passes, one that does not fails under its
# own name saying why, and so do an entry the batch left no result for and one
# whose verdict was never written.
set(contract_data "${CMAKE_CURRENT_SOURCE_DIR}/data/fixture-contract")
set(contract_out "${CMAKE_CURRENT_BINARY_DIR}/fixture-contract")
glint_entry_line(met "${contract_out}/met.verdict" RESULT "${contract_data}/judged" EXPECT 1
                 -DDIAGNOSIS=light-reversed -DFAILS=lambert/sphere-point)
glint_entry_line(wrong "${contract_out}/wrong-diagnosis.verdict" RESULT "${contract_data}/judged" EXPECT 1
                 -DDIAGNOSIS=normal-not-renormalised)
glint_entry_line(code "${contract_out}/wrong-exit.verdict" RESULT "${contract_data}/judged" EXPECT 0)
glint_entry_line(missing "${contract_out}/no-result.verdict" RESULT "${contract_data}/absent" EXPECT 0)
glint_write_if_changed("${contract_out}/entries.cmake" "${met}\n${wrong}\n${code}\n${missing}\n")
add_test(NAME corpus-contract/fixture-judges
         COMMAND ${CMAKE_COMMAND} -DEXPECT_RUN=0 -DENTRIES=${contract_out}/entries.cmake
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/batch_fixture.cmake" -- ${CMAKE_COMMAND} -E true)
set_tests_properties(corpus-contract/fixture-judges PROPERTIES FIXTURES_SETUP fixture-contract
                     PASS_REGULAR_EXPRESSION "batch_fixture: 3 entries fail their expectations")
add_test(NAME corpus-contract/entry-met COMMAND ${entry_verdict} "${contract_out}/met.verdict"
                                                "${contract_data}/judged.out")
foreach(contract "wrong-diagnosis;expected the diagnosis normal-not-renormalised, got 'light-reversed'"
                 "wrong-exit;expected exit code 0, got 1" "no-result;the batch left no result for this entry"
                 "never-judged;no verdict for this entry")
  list(GET contract 0 name)
  list(GET contract 1 want)
  add_test(NAME corpus-contract/entry-${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DMATCH=${want}" -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake" --
                   ${entry_verdict} "${contract_out}/${name}.verdict")
  set_tests_properties(corpus-contract/entry-${name} PROPERTIES FIXTURES_REQUIRED fixture-contract)
endforeach()
set_tests_properties(corpus-contract/entry-met PROPERTIES FIXTURES_REQUIRED fixture-contract)
# words.txt's and the valid category's contracts can fail: another mistake's words for a
# light-reversed shader, and "no diagnosis" asserted of a buggy shader that has one.
add_test(NAME corpus-contract/words-wrong
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 -DRESULT=${corpus_results}/lambert/buggy/light-reversed
                 -DWORDS_FILE=${CMAKE_CURRENT_SOURCE_DIR}/data/words-wrong.txt
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/batch_entry.cmake")
add_test(NAME corpus-contract/no-diagnosis-of-buggy
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 -DRESULT=${corpus_results}/lambert/buggy/light-reversed -DNO_DIAGNOSIS=1
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/batch_entry.cmake")
set_tests_properties(corpus-contract/words-wrong corpus-contract/no-diagnosis-of-buggy
                     PROPERTIES FIXTURES_REQUIRED "corpus-lambert" WILL_FAIL TRUE)
# NO_FIX can fail: a pinned buggy shader's check searched (its fix.txt holds a fix).
add_test(NAME "corpus-contract/no-fix-on-a-searched-check"
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1 -DRESULT=${corpus_results}/lambert/buggy/normal-not-renormalised -DNO_FIX=1
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/batch_entry.cmake")
set_tests_properties("corpus-contract/no-fix-on-a-searched-check" PROPERTIES FIXTURES_REQUIRED "corpus-lambert"
                     WILL_FAIL TRUE)
# One `glint batch` test NAME over corpus-lists/STEM.json (the entries in the
# list ENTRIES_VAR names) whose results the batch fixture judges against
# corpus-lists/STEM.entries.cmake (the verdict lines VERDICTS_VAR names), writing under OUT.
function(glint_corpus_batch_test name stem entries_var verdicts_var out)
  string(JOIN ",\n " entries ${${entries_var}})
  set(list_file "${CMAKE_CURRENT_BINARY_DIR}/corpus-lists/${stem}.json")
  glint_write_if_changed("${list_file}" "[${entries}]\n")
  string(JOIN "\n" verdicts ${${verdicts_var}})
  set(entries_file "${CMAKE_CURRENT_BINARY_DIR}/corpus-lists/${stem}.entries.cmake")
  glint_write_if_changed("${entries_file}" "${verdicts}\n")
  add_test(NAME "${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT_RUN=0 -DENTRIES=${entries_file}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/batch_fixture.cmake" --
                   $<TARGET_FILE:glint> batch "${list_file}" --out "${out}")
endfunction()
list(REMOVE_DUPLICATES corpus_tasks)
foreach(task IN LISTS corpus_tasks)
  string(REPLACE "-" "_" var "${task}")
  # The whole task's list as well, for a rerun by hand (`glint batch corpus-lists/<task>.json --out DIR`)
  # and the scripts that compare or pin a task's results; ctest runs the shards' lists.
  string(JOIN ",\n " entries ${corpus_entries_${var}})
  glint_write_if_changed("${CMAKE_CURRENT_BINARY_DIR}/corpus-lists/${task}.json" "[${entries}]\n")
  foreach(shard RANGE 1 ${shards_${var}})
    glint_corpus_batch_test("corpus-batch/${task}/${shard}" "${task}-${shard}" corpus_entries_${var}_${shard}
                            corpus_verdicts_${var}_${shard} "${corpus_results}")
    # corpus-<task> is the whole task (every shard), corpus-<task>-<k> one shard.
    # COST: without ctest's cost data (a fresh clone, CI) the longest tests start first.
    # TIMEOUT: diagnoses and repair searches of ~30 shaders in one process, past the preset's per-test limit.
    set_tests_properties("corpus-batch/${task}/${shard}" PROPERTIES FIXTURES_SETUP "corpus-${task};corpus-${task}-${shard}"
                         COST 30 TIMEOUT 1800)
  endforeach()
endforeach()
# Every pinned fix, its repaired pair (written by corpus-batch/<task>/<k> with
# --fix-out) checked again in one batch per shard: each must pass.
if(corpus_fix_tasks)
  list(REMOVE_DUPLICATES corpus_fix_tasks)
endif()
foreach(task_shard IN LISTS corpus_fix_tasks)
  string(REPLACE "/" ";" parts "${task_shard}")
  list(GET parts 0 task)
  list(GET parts 1 shard)
  string(REPLACE "-" "_" var "${task}_${shard}")
  glint_corpus_batch_test("corpus-fix-batch/${task}/${shard}" "${task}-${shard}-fixed" corpus_fix_entries_${var}
                          corpus_fix_verdicts_${var} "${corpus_results}-fixed")
  set_tests_properties("corpus-fix-batch/${task}/${shard}" PROPERTIES FIXTURES_SETUP "corpus-fix-${task}-${shard}"
                       FIXTURES_REQUIRED "corpus-${task}-${shard}" COST 5 TIMEOUT 1800)
endforeach()

# The repair search's time cap: stopped by it (a microsecond, passed before the
# first candidate), and the same search uncapped finds its fix.
set(time_cap_shader "${PROJECT_SOURCE_DIR}/tests/corpus/lambert/buggy/alpha-not-one")
foreach(side capped uncapped)
  set(cap_args)
  set(capped_flag 0)
  if(side STREQUAL "capped")
    set(cap_args --fix-wall-cap 0.000001)
    set(capped_flag 1)
  endif()
  add_test(NAME "repair/time-cap-${side}"
           COMMAND ${CMAKE_COMMAND} -DCAPPED=${capped_flag}
                   "-DJSON=${CMAKE_CURRENT_BINARY_DIR}/repair-time-cap-${side}.json"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/repair_time_cap.cmake" --
                   $<TARGET_FILE:glint> check --task lambert "${time_cap_shader}/shader.vert"
                   "${time_cap_shader}/shader.frag" --timeout 60 ${cap_args} ${glint_root_args})
endforeach()

# 3. The CLI's contract.
function(glint_cli_test name code match)
  add_test(NAME "cli/${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} "-DMATCH=${match}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake" -- $<TARGET_FILE:glint> ${ARGN})
endfunction()
set(data "${CMAKE_CURRENT_SOURCE_DIR}/data")
glint_cli_test(help 0 "check.*run.*bless" --help)
glint_cli_test(check-help 0 "--bind" check --help)
glint_cli_test(no-verb 3 "" )
glint_cli_test(unknown-task 3 "not one of" check --task toon ${PROJECT_SOURCE_DIR}/shaders/lambert.vert
               ${PROJECT_SOURCE_DIR}/shaders/lambert.frag ${glint_root_args})
glint_cli_test(missing-shader 3 "cannot read shader file" check --task lambert /nonexistent.vert /nonexistent.frag
               ${glint_root_args})
glint_cli_test(malformed-case 3 "bad-syntax.toml:4:" run "${data}/bad-syntax.toml" ${glint_root_args})
glint_cli_test(unknown-key 3 "unknown-key.toml:9: unknown key camera.postion" run "${data}/unknown-key.toml" ${glint_root_args})
glint_cli_test(unused-parameter 3 "lambert-with-ks.toml:11: material.ks: task lambert does not use it"
               run "${data}/lambert-with-ks.toml" ${glint_root_args})
glint_cli_test(unbound-uniform 3 "active uniform vec3 tint has no binding; use --bind tint=SEMANTIC"
               check --task lambert "${data}/tinted.vert" "${data}/tinted.frag" ${glint_root_args})
glint_cli_test(bound-uniform 0 "verdict: PASS"
               check --task lambert "${data}/tinted.vert" "${data}/tinted.frag" --bind tint=1,1,1 ${glint_root_args})
# A correct Blinn-Phong shader written with the accepted 4s exponent, every case
# at shininess 10^5: it passes (issue 10 saw it fail a pixel and get a diagnosis).
glint_cli_test(four-s-at-shininess-1e5 0 "verdict: PASS"
               check --task blinn-phong "${CMAKE_CURRENT_SOURCE_DIR}/corpus/blinn-phong/valid/exponent-4s/shader.vert"
               "${CMAKE_CURRENT_SOURCE_DIR}/corpus/blinn-phong/valid/exponent-4s/shader.frag" --param shininess=100000
               --timeout 60 ${glint_root_args} ${glint_mesh_args})
# One value per --bind: the shader files after it are still the pair.
glint_cli_test(bind-before-files 0 "verdict: PASS"
               check --task lambert --bind tint=1,1,1 "${data}/tinted.vert" "${data}/tinted.frag" ${glint_root_args})
glint_cli_test(syntax-error-points-at-line 2 "shader.frag:22: error: syntax error"
               check --task lambert "${CMAKE_CURRENT_SOURCE_DIR}/corpus/lambert/broken/syntax-error/shader.vert"
               "${CMAKE_CURRENT_SOURCE_DIR}/corpus/lambert/broken/syntax-error/shader.frag" ${glint_root_args})
glint_cli_test(driver-link-error 2 "fragmentTint' has no matching output"
               check --task lambert "${CMAKE_CURRENT_SOURCE_DIR}/corpus/lambert/broken/unwritten-varying/shader.vert"
               "${CMAKE_CURRENT_SOURCE_DIR}/corpus/lambert/broken/unwritten-varying/shader.frag" ${glint_root_args})
glint_cli_test(accounting-table 0 "case +verdict +max LSB +RMSE LSB +failing +GL ms +ref ms +total ms"
               check --task lambert ${PROJECT_SOURCE_DIR}/shaders/lambert.vert ${PROJECT_SOURCE_DIR}/shaders/lambert.frag
               --repeat 3 ${glint_root_args})
# --verbose keeps every figure the default text leaves out (issue 19): per case
# stability, the mistakes that explain it, the accounting table, the diagnosis's figures.
glint_cli_test(verbose-keeps-detail 1
               "stability: .*explained by: .*case +verdict +max LSB.*diagnosis: .*diagnosis figures: normal-not-renormalised"
               check --task phong "${CMAKE_CURRENT_SOURCE_DIR}/corpus/phong/buggy/normal-not-renormalised/shader.vert"
               "${CMAKE_CURRENT_SOURCE_DIR}/corpus/phong/buggy/normal-not-renormalised/shader.frag" --verbose
               --timeout 60 ${glint_root_args} ${glint_mesh_args})
glint_cli_test(repeat-rejects-zero 3 "repeat" check --task lambert ${PROJECT_SOURCE_DIR}/shaders/lambert.vert
               ${PROJECT_SOURCE_DIR}/shaders/lambert.frag --repeat 0 ${glint_root_args})
glint_cli_test(stability-table 0 "phong/stiff/shininess-0 +pass +0 +[0-9]+ .*pow\\(x, y\\)"
               stability ${PROJECT_SOURCE_DIR}/cases/phong/stiff ${glint_root_args})

# expect_exit.cmake's FIT (fit.txt): diagnosis.fit.PARAM within [MIN, MAX]; out
# of range or missing fails the test (a hand-written report, no glint run).
function(glint_fit_test name fit)
  add_test(NAME "cli/fit-${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=0 -DJSON=${data}/fit-report.json "-DFIT=${fit}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake" -- ${CMAKE_COMMAND} -E true)
  if(ARGC GREATER 2)  # must fail, saying why
    set_tests_properties("cli/fit-${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${ARGV2}")
  endif()
endfunction()
glint_fit_test(within "ka:1.9:2.1,shininess:0.95:1.05")
glint_fit_test(below "ka:2.05:3" "diagnosis.fit.ka = 2.04, outside \\[2.05, 3\\]")
glint_fit_test(above "shininess:0.5:0.99" "diagnosis.fit.shininess = 1.0, outside \\[0.5, 0.99\\]")
glint_fit_test(missing "kd:0:10" "the report has no number diagnosis.fit.kd")
# 4. A sample for the sanitize preset (ASan + UBSan), small enough for CI:
#    a case per model family, a valid, a buggy and a broken shader, a hostile one.
# The sample's own checks: one process each (the case and corpus tests read per-task fixtures,
# a whole task's corpus, too slow under ASan for CI).
set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
glint_cli_test(sample-buggy-diagnosed 1 "diagnosis: the light vector points from the light"
               check --task phong "${corpus}/phong/buggy/light-reversed/shader.vert"
               "${corpus}/phong/buggy/light-reversed/shader.frag" --timeout 120 ${glint_root_args} ${glint_mesh_args})
glint_cli_test(sample-valid-es100 0 "verdict: PASS"
               check --task lambert "${corpus}/lambert/valid/glsl-es-100/shader.vert"
               "${corpus}/lambert/valid/glsl-es-100/shader.frag" --bind "normalMatrix=Normal Matrix" --timeout 120
               ${glint_root_args} ${glint_mesh_args})
glint_cli_test(sample-hostile "1" "(TIMEOUT|CRASH|FAIL)"
               check --task lambert "${corpus}/lambert/hostile/endless-loop/shader.vert"
               "${corpus}/lambert/hostile/endless-loop/shader.frag" --timeout 4 ${glint_root_args})
set(glint_sanitize_sample
  cli/sample-buggy-diagnosed cli/sample-valid-es100 cli/sample-hostile cli/syntax-error-points-at-line
  cli/driver-link-error cli/bound-uniform cli/unbound-uniform cli/malformed-case)
set_property(TEST ${glint_sanitize_sample} APPEND PROPERTY LABELS sanitize-sample)

# The shader sanitizer's verdict (issue 24 item 2): a Gouraud shader clamping
# after pow, not before, passes on llvmpipe but its pow(negative, s) decides
# judged pixels; the case fails with the operation, the line and the change.
glint_cli_test(sanitizer-pow-verdict 1
               "pow\\(x, y\\) with x < 0, or x = 0 and y <= 0 \\(shader.vert:35\\) decides [0-9]+ px: undefined in GLSL, so a browser or GPU may show them otherwise — clamp the dot product before pow, as the handout hints"
               check --task gouraud "${CMAKE_CURRENT_SOURCE_DIR}/corpus/gouraud/buggy/pow-clamped-after/shader.vert"
               "${CMAKE_CURRENT_SOURCE_DIR}/corpus/gouraud/buggy/pow-clamped-after/shader.frag" --timeout 60 ${glint_root_args})
