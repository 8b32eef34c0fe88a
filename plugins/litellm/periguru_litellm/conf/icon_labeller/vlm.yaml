# A multimodal model through litellm names the icons: one request per screen (the icons not seen
# before, numbered in one picture), labels kept per crop. model: any litellm model that reads
# images; the key is read from the provider's variable (OPENAI_API_KEY, ...) or api_key_env.
# `periguru +icon_labeller=vlm icon_labeller.model=gpt-4o --cfg job` shows every parameter (the
# model defaults to gpt-4o).
defaults:
  - /schema/icon_labeller/vlm@_here_
