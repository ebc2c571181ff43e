# The joint family for tests: one encoder, three heads; seconds to train.
seed: 3
family: joint
data: {train: 1000, dev: 120, test: 120, noise: 0.0, real: [huric], real_repeat: 1}
embeddings: {kind: onehot, cap: 0}
models:
  encoder: {hidden: 32, word_dim: 32, char_filters: 16, layers: 1}
training: {epochs: 6, batch_size: 32, lr: 0.005, patience: 2, word_dropout: 0.05, min_count: 1, threads: 2}
