"""The annotated command generator: grammar templates + arena vocabulary -> training instructions."""
