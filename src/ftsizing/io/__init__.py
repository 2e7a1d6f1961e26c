"""Files and errors, below everything else: resources, results, run directories, checks."""
