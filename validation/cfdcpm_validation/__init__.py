"""CFD-CPM's validation pipeline: the section 11 metrics of docs/model.md of CPM, DEM and
MP-PIC runs, with error bars, and the report that compares them
(docs/validation.md; driver: validation/validate.py, scripts/run-validation.sh)."""
