"""Privacy: what may leave the machine, and what never does.

- `redact`: card numbers, IBANs, phone numbers, e-mail addresses and one-time codes masked in the
  text and blurred in the picture that a backend gets (`privacy.redact=true`);
- `secrets`: API keys and other secrets scrubbed from logs, episode files and reports.
"""
