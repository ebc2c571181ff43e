# The paper's published figures (Martins, Custódio, Ventura, "A deep learning approach for
# understanding natural language commands for mobile service robots"), table by table, as the
# report sets them beside ours. Each is the paper's "accuracy" on its own generated GPSR and
# FBM3 test sets; for slot filling, its per-phrase accuracy of the slot output (our slot
# column is seqeval F1 on our test phrases: the same task, not the same measure).
# Keys: the report's table, its row, then domain: {task: figure}.
vectors:          # word input, BLSTM 1 layer of 500 cells (tables 1 and 2)
  one-hot:         {gpsr: {action: 0.826, slots: 0.817}, fbm3: {action: 0.934, slots: 0.653}}
  word2vec (ours): {gpsr: {action: 0.863, slots: 0.871}, fbm3: {action: 0.985, slots: 0.675}}
  GloVe 6B:        {gpsr: {action: 0.934, slots: 0.895}, fbm3: {action: 0.978, slots: 0.687}}
approach:         # slot filling, BLSTM 1x500, GloVe (table 3)
  approach 1: {gpsr: {slots: 0.895}, fbm3: {slots: 0.687}}
  approach 2: {gpsr: {slots: 0.874}, fbm3: {slots: 0.637}}
cell:             # 1 layer of 500 cells (tables 4 and 7)
  RNN:  {gpsr: {action: 0.869, slots: 0.836}, fbm3: {action: 0.894, slots: 0.584}}
  LSTM: {gpsr: {action: 0.931, slots: 0.873}, fbm3: {action: 0.978, slots: 0.637}}
architecture:     # tables 5, 6, 8 and 9 (the paper's sizes: 1x500, 2x500, 2x250)
  LSTM:         {gpsr: {action: 0.931, slots: 0.873}, fbm3: {action: 0.978, slots: 0.637}}
  DLSTM:        {gpsr: {action: 0.900, slots: 0.922}, fbm3: {action: 0.969, slots: 0.648}}
  BLSTM:        {gpsr: {action: 0.934, slots: 0.895}, fbm3: {action: 0.978, slots: 0.687}}
  DBLSTM 2x250: {gpsr: {action: 0.923, slots: 0.914}, fbm3: {action: 0.917, slots: 0.728}}
  DBLSTM 2x500: {gpsr: {action: 0.908, slots: 0.947}, fbm3: {action: 0.903, slots: 0.762}}
# The configuration the paper chose for its final model: action LSTM 1x500, slots DBLSTM 2x500.
final: {detector: LSTM, tagger: DBLSTM 2x500}
