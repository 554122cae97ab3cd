"""Presentation: figures, templates, rendering. Computes no physics."""
