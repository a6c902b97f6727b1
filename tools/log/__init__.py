"""`offroad log`: inspect what a drive or an emulator run recorded."""
