def h_dark_quiet_four_then_two_alerts():
    """Light off to be sure, a little over four quiet seconds, then two alerts spaced out."""
    lights_off()
    wait(seconds=4.3)
    play_sound(sound="alert")
    wait(seconds=1.5)
    play_sound(sound="alert")
    wait(seconds=1.0)
