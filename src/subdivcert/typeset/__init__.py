"""Typesetting: mathematics, text and the LaTeX twins of the generated CSV tables (no mathematics is computed here)."""
