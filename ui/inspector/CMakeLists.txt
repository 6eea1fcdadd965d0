# ui/inspector sources (kg_ui).
