"""Offline speech recognition (faster-whisper, PocketSphinx) and the FBM3 results-file runner."""
