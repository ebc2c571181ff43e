"""Experiments above training: benchmarks that train or run models to compare them, one module
per benchmark (``python -m robot_nlu bench NAME``), and the paper's tables (``report``). What
they score with is robot_nlu.evaluation, below training, which training scores with too."""
