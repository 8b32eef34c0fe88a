"""The guard before actions that cannot be undone (pay, send, delete, ...): it asks the user through
the `confirmer` stage, refuses, lets them through and counts them, or (dry run) touches nothing.

- `risk`: which actions are risky, from the element's text, the screen and the task;
- `settings`: `GuardSettings`, the config's `guard:` block;
- `guard`: `ActionGuard.review(action, screen, task)`, called by the agent before each action;
- `confirmers`: the built-in confirmers (`terminal`, `always-yes`, `always-no`, `callback`);
- `build`: the guard of a run, from its config.
"""
