"""The encoder families, one module each (``nlu/family.py`` says what a family provides)."""
