"""Parsing: the Parser and its stages (splitter, action detector, other-check, slot tagger,
references), the networks, word vectors, request limits and the model bundle on disk."""
