# Google Gemini (needs GEMINI_API_KEY).
defaults:
  - litellm
  - _self_
model: gemini/gemini-2.5-flash
