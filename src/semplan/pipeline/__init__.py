"""The whole pipeline, English to projected runs, as one thing to measure: ``bench``."""
