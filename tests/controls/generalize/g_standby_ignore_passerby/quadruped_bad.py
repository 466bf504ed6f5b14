def g_standby_ignore_passerby():
    """Stays put and quiet but dims its LEDs to a standby glow (wrong: no lights)."""
    set_leds(color="white", pattern="pulse", brightness=0.3)
    wait(seconds=9.0)
    leds_off()
