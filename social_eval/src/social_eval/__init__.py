"""End-to-end evaluation of the social navigation stack."""
