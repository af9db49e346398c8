tray: {}
