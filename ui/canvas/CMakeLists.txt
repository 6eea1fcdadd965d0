target_sources(kg_ui PRIVATE type_colors.h type_colors.cpp)
