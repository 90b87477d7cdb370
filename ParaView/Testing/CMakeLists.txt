# Plugin tests (added below).
