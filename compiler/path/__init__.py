"""Path models: the pieces and samples of each weld path and the torch frame at every sample.

What the search solves; nothing is added to a path after it is built.
"""
