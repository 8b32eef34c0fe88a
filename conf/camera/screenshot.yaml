name: screenshot
