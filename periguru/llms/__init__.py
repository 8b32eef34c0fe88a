"""LLM backends: everything that turns a prompt into a reply ending with one action call."""
