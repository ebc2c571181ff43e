"""Measuring: the annotation conventions' metrics (a Metrics record), a parser run over gold
instructions (harness), the paper's tables (report), the peers we compare with, and the
benchmarks."""
