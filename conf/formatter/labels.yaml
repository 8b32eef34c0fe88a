name: labels
leaves_only: true
