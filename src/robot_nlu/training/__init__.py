"""Training a parser from generated and real data: configuration, examples, the trainer,
the metrics card, and word vectors trained on an offline corpus."""
