# The repository is self-contained: no tracked file points at notes outside it, and
# docs/method.md keeps every section the code points at. Needs a git checkout (fails otherwise).
add_test(NAME self_contained
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.py ${PROJECT_SOURCE_DIR})
