"""Files in and tables out, without Excel: case files, study files, TOML, input errors and
exit codes, and the result tables (CSV, JSON)."""
