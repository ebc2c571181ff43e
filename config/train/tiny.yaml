# A model for tests and smoke checks: seconds to train, far from the shipped accuracy.
seed: 3
data: {train: 1000, dev: 120, test: 120, noise: 0.0, real: [huric], real_repeat: 1}
embeddings: {kind: onehot, cap: 0}
models:
  splitter: {hidden: 32, word_dim: 32, char_filters: 16}
  detector: {hidden: 32, word_dim: 32, char_filters: 16}
  tagger: {hidden: 32, word_dim: 32, char_filters: 16}
training: {epochs: 4, batch_size: 32, lr: 0.005, patience: 2, word_dropout: 0.05, min_count: 1, threads: 2}
