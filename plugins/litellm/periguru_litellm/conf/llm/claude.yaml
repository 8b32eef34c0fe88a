# Anthropic Claude (needs ANTHROPIC_API_KEY).
defaults:
  - litellm
  - _self_
model: anthropic/claude-sonnet-4-5
