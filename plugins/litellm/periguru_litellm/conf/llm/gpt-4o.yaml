# OpenAI GPT-4o (needs OPENAI_API_KEY). The paper ran it without the screenshot: agent.use_image=false.
defaults:
  - litellm
  - _self_
model: gpt-4o
