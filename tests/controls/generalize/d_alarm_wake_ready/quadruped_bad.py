def d_alarm_wake_ready():
    """A happy sound and a light (wrong: it stays lying on the floor)."""
    play_sound(sound="happy")
    set_leds(color="green", pattern="solid", duration=2.0)
    wait(seconds=2.0)
