# Node-library plugins used by tst_plugin and tst_plugin_sdk. They are real Qt
# plugins, built exactly as a third-party library would be: a MODULE linking
# kg_graph, whose root object implements kg::NodeLibrary and whose metadata (the .json
# next to the source, embedded by moc) carries {"apiVersion": N, "version": "..."}.
#
# In ${KG_PLUGIN_DIR}/test (tst_plugin reads it through KG_PLUGIN_DIR):
#  kg_test_plugin_good        apiVersion 1; registers "plugin.double" (y = 2x).
#  kg_test_plugin_badversion  apiVersion 999 in its metadata; the loader must refuse
#                             it from the metadata alone, before instantiating it.
# In ${KG_PLUGIN_DIR}/refused (tst_plugin_sdk: each must be refused in one line):
#  kg_test_plugin_noentry     a plain shared object: no Qt plugin entry point.
#  kg_test_plugin_clash       registers a valid type and a built-in's name: its
#                             registration fails, so none of its types may stay.
set(KG_TEST_PLUGIN_DIR ${KG_PLUGIN_DIR}/test)

foreach(plugin good badversion)
  set(target kg_test_plugin_${plugin})
  add_library(${target} MODULE ${plugin}_plugin.cpp ${plugin}.json)
  target_link_libraries(${target} PRIVATE kg_graph kg_warnings)
  set_target_properties(${target} PROPERTIES
    AUTOMOC ON
    LIBRARY_OUTPUT_DIRECTORY ${KG_TEST_PLUGIN_DIR})
endforeach()

add_library(kg_test_plugin_clash MODULE clash_plugin.cpp clash.json)
target_link_libraries(kg_test_plugin_clash PRIVATE kg_graph kg_warnings)
add_library(kg_test_plugin_noentry MODULE noentry_plugin.cpp)
target_link_libraries(kg_test_plugin_noentry PRIVATE kg_warnings)
set_target_properties(kg_test_plugin_clash kg_test_plugin_noentry PROPERTIES
  AUTOMOC ON
  LIBRARY_OUTPUT_DIRECTORY ${KG_PLUGIN_DIR}/refused)

add_custom_target(kg_test_plugins DEPENDS kg_test_plugin_good kg_test_plugin_badversion
                                          kg_test_plugin_clash kg_test_plugin_noentry)
