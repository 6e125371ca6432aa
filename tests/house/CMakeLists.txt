# Checks of the house itself (issue 20): how the libraries depend on each other.
# Each library includes only the domains it declares (lib/NAME/CMakeLists.txt DEPS), so that
# "an undeclared dependency does not compile" holds even where a public link would hide it.
add_test(NAME house.includes_are_declared_dependencies
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py ${PROJECT_SOURCE_DIR})
set_tests_properties(house.includes_are_declared_dependencies PROPERTIES LABELS "unit" TIMEOUT 60)
# Every HDF5 path and attribute name of a graceloop file is named by its declaration
# (lib/io/layout.hpp; tools/layout.json for the Python tools), not spelled as a literal.
add_test(NAME house.layout_names_come_from_declarations
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layout_literals.py ${PROJECT_SOURCE_DIR})
set_tests_properties(house.layout_names_come_from_declarations PROPERTIES LABELS "unit" TIMEOUT 60)
