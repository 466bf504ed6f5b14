def x_two_alerts_then_blue_three_seconds():
    """Alerts a second apart, then blue switched off by hand after 3 s."""
    play_sound(sound="alert")
    wait(seconds=1.0)
    play_sound(sound="alert")
    wait(seconds=1.0)
    set_leds(color="blue", brightness=0.6)
    wait(seconds=3.0)
    leds_off()
    wait(seconds=0.2)
