"""reportgen: reproducible floating-slab / floating-tie track design reports.

Physics after J.E. Manning, D.C. Hyland and G. Tocci, *Vibration Prediction
Model for Floating-Slab Rail Transit Track*, US DOT UMTA-MA-06-0025-75-13 (1975).
"""

__version__ = "0.1.0"
