"""`periguru-bench`: task suites under a configuration, the paper's Table I, reports."""
