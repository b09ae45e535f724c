"""Every command line, one module each (`python -m quadfmu.cli.<command>`), and the options
they share."""
