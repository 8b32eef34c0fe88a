name: document
