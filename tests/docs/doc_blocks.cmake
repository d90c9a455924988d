# mvdc_extract_doc_blocks(MD OUT_DIR CPP_VAR YAML_VAR): the fenced ```cpp and ```yaml blocks of
# the Markdown file MD, written into OUT_DIR so that a test compiles and runs them
# (tests/docs/CMakeLists.txt, docs/hardware.md). Every block must start with a line naming it:
# "// NAME.cc: ..." for C++, "# NAME.yaml: ..." for YAML; NAME.cc / NAME.yaml is written only when
# its text changed (no needless rebuild). A C++ file gets a #line directive and a YAML file leading
# blank lines, so that a compiler's or the graph loader's error names the line of MD. CPP_VAR and
# YAML_VAR receive the NAMEs in the order of the page. A block without its name line, a name used
# twice or an unclosed fence stops with "MD:LINE: error: ...". Works in a project and with cmake -P.
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_minimum_required(VERSION 3.20)  # the policies of a project
endif()

# the error on one line (a FATAL_ERROR's text is wrapped), then the stop
function(_mvdc_block_error text)
  message(NOTICE "${text}")
  message(FATAL_ERROR "the code blocks of a page could not be extracted (the error above)")
endfunction()

function(_mvdc_write_if_changed path text)
  if(EXISTS "${path}")
    file(READ "${path}" old)
    if(old STREQUAL text)
      return()
    endif()
  endif()
  file(WRITE "${path}" "${text}")
endfunction()

function(mvdc_extract_doc_blocks md out_dir cpp_var yaml_var)
  file(READ "${md}" content)
  file(MAKE_DIRECTORY "${out_dir}")
  set(cpp_names "")
  set(yaml_names "")
  set(offset 0)  # of the unread rest in content
  set(rest "${content}")
  set(line 1)    # the line of MD that rest starts on
  while(TRUE)
    string(REGEX MATCH "(^|\n)```(cpp|yaml)\n" fence "${rest}")
    if(fence STREQUAL "")
      break()
    endif()
    string(FIND "${rest}" "${fence}" at)
    string(LENGTH "${fence}" fence_length)
    set(kind "${CMAKE_MATCH_2}")
    # the lines before the block's first line
    math(EXPR skip "${at} + ${fence_length}")
    string(SUBSTRING "${rest}" 0 ${skip} before)
    string(REGEX MATCHALL "\n" newlines "${before}")
    list(LENGTH newlines n)
    math(EXPR first_line "${line} + ${n}")
    string(SUBSTRING "${rest}" ${skip} -1 rest)
    string(FIND "${rest}" "\n```" end)
    if(end EQUAL -1)
      _mvdc_block_error("${md}:${first_line}: error: the ```${kind} block is not closed")
    endif()
    math(EXPR end "${end} + 1")  # the block's text ends with its last newline
    string(SUBSTRING "${rest}" 0 ${end} block)
    string(REGEX MATCHALL "\n" newlines "${block}")
    list(LENGTH newlines n)
    math(EXPR line "${first_line} + ${n}")
    string(SUBSTRING "${rest}" ${end} -1 rest)
    if(kind STREQUAL "cpp")
      if(NOT block MATCHES "^// ([A-Za-z0-9_]+)\\.cc")
        _mvdc_block_error("${md}:${first_line}: error: a ```cpp block must start with '// NAME.cc: ...' (its test's name)")
      endif()
      set(name "${CMAKE_MATCH_1}")
      if(name IN_LIST cpp_names)
        _mvdc_block_error("${md}:${first_line}: error: a second ```cpp block named ${name}.cc")
      endif()
      list(APPEND cpp_names "${name}")
      _mvdc_write_if_changed("${out_dir}/${name}.cc"
        "// Generated from ${md} (tests/docs/doc_blocks.cmake): edit the page, not this file.\n#define main mvdc_doc_example_main\n#line ${first_line} \"${md}\"\n${block}")
    else()
      if(NOT block MATCHES "^# ([A-Za-z0-9_]+)\\.yaml")
        _mvdc_block_error("${md}:${first_line}: error: a ```yaml block must start with '# NAME.yaml: ...' (its test's name)")
      endif()
      set(name "${CMAKE_MATCH_1}")
      if(name IN_LIST yaml_names)
        _mvdc_block_error("${md}:${first_line}: error: a second ```yaml block named ${name}.yaml")
      endif()
      list(APPEND yaml_names "${name}")
      # line 1: a comment; then blank lines, so that the block's lines keep their MD numbers
      set(text "# Generated from ${md} (tests/docs/doc_blocks.cmake); its line numbers are the page's.\n")
      foreach(i RANGE 2 ${first_line})
        if(i LESS first_line)
          string(APPEND text "\n")
        endif()
      endforeach()
      _mvdc_write_if_changed("${out_dir}/${name}.yaml" "${text}${block}")
    endif()
  endwhile()
  set(${cpp_var} "${cpp_names}" PARENT_SCOPE)
  set(${yaml_var} "${yaml_names}" PARENT_SCOPE)
endfunction()

# cmake -DMD=FILE -DOUT_DIR=DIR -P doc_blocks.cmake: extracts and prints the names (the self-test)
if(CMAKE_SCRIPT_MODE_FILE STREQUAL CMAKE_CURRENT_LIST_FILE)
  mvdc_extract_doc_blocks("${MD}" "${OUT_DIR}" cpp yaml)
  message("cpp: ${cpp}; yaml: ${yaml}")
endif()
