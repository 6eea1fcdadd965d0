# ui/shell sources (kg_ui).
