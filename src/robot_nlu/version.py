"""The library's version (package.xml's), which bundles record beside the others they were made with."""
__version__ = "0.1.0"
