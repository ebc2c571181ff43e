# The MiniLM family for tests: the pretrained transformer under the joint heads, on a few
# hundred instructions; a minute or so to train on 2 cores.
seed: 3
family: minilm
data: {train: 200, dev: 40, test: 60, noise: 0.0, real: [huric], real_repeat: 1}
embeddings: {kind: onehot, cap: 0}
transformer: {lr: 1.0e-4}
training: {epochs: 2, batch_size: 32, lr: 0.003, patience: 1, word_dropout: 0.0, min_count: 1, threads: 2}
