"""GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
The shipped model artifacts (package data of flexjac.artifacts)."""
