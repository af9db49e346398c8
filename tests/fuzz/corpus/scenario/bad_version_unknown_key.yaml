version: 2
tray: {}
unknown_key: 1
