"""Pieces shared by the project's pythonfmu slaves; packed into every FMU's resources."""
