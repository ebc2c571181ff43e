# GPSR, the MiniLM family: all-MiniLM-L6-v2 fine-tuned under the joint heads, from the sources of gpsr.yaml
# with 8000 generated commands rather than 14000 and 2 epochs, so that it trains in under 40 min on 2 CPU
# cores; so trained it is behind the recurrent default (docs/models.md), and no bundle of it is shipped.
# `python -m robot_nlu train --config config/train/gpsr-minilm.yaml --out models/gpsr-minilm`
domain: gpsr
arena: default
seed: 1
data: {train: 8000, dev: 1500, test: 3000, noise: 0.02, typos: 0.01, real: [huric], real_repeat: 8,
       real_dev: 0.15, competition: 0.2,
       slurp_repeat: 2, slurp_calibrate: [recommendation, takeaway, audio, alarm, music],
       slurp_test: [lists, transport, social, cooking, news]}
embeddings: {kind: onehot, cap: 0}   # the transformer reads pieces, not word vectors
rejection: margin   # drawn on the SLURP scenarios left out of training (slurp_calibrate)
family: minilm
transformer: {lr: 6.0e-5, dropout: 0.1, per_channel: true}
training: {epochs: 2, batch_size: 64, lr: 0.002, patience: 2, word_dropout: 0.0, min_count: 2, threads: 2}
