# FBM3, the paper's three networks: `python -m robot_nlu train --config config/train/fbm3-separate.yaml --out models/fbm3-separate`
domain: fbm3
arena: default
seed: 1
data: {train: 14000, dev: 1500, test: 3000, noise: 0.02, typos: 0.01, real: [huric], real_repeat: 8,
       real_dev: 0.15,
       slurp_repeat: 2, slurp_calibrate: [recommendation, takeaway, audio, alarm, music],
       slurp_test: [lists, transport, social, cooking, news]}
embeddings: {kind: glove, cap: 50000}
approach: 1
crf: false
rejection: margin   # drawn on the SLURP scenarios left out of training (slurp_calibrate)
family: separate
models:
  splitter: {cell: lstm, layers: 1, hidden: 128, bidirectional: true}
  detector: {cell: lstm, layers: 1, hidden: 128, bidirectional: true}
  tagger: {cell: lstm, layers: 2, hidden: 128, bidirectional: true}
training: {epochs: 6, batch_size: 64, lr: 0.002, patience: 2, word_dropout: 0.15, min_count: 2, threads: 2,
           network_epochs: {splitter: 10, detector: 4, tagger: 5}}
