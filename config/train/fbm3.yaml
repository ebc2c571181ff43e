# FBM3, the joint family (one recurrent encoder, three heads; three networks averaged), the default, shipped as models/fbm3:
# `python -m robot_nlu train --config config/train/fbm3.yaml --out models/fbm3`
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
family: joint
models:
  encoder: {cell: lstm, layers: 2, hidden: 128, bidirectional: true}
training: {epochs: 6, batch_size: 64, lr: 0.002, patience: 2, word_dropout: 0.15, min_count: 2, threads: 2,
           network_epochs: {joint: 10}, members: 3}
