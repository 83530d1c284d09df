"""CFD-CPM's validation pipeline: the spec's section 11 metrics of CPM, DEM and
MP-PIC runs, with error bars, and the report that compares them
(docs/validation.md; driver: validation/validate.py, scripts/run-validation.sh)."""
