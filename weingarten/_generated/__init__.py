"""Generated source: closed forms exported by derivations/export.py. Do not edit by hand."""
