"""One module per paper: its published values (transcribed as data, with provenance) and a claim ledger."""
