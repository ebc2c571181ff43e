"""What flows and where it comes from: records (Instruction, Command, Slot), domains, arenas,
spoken-style text, YAML with line numbers, and the annotated command generator."""
