"""placeholder: filled by its section's work."""
