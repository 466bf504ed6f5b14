def f_charging_heard_you():
    """A blinking light and a beep from where it stands charging."""
    listen(timeout=5.0)
    set_leds(color="cyan", pattern="blink", duration=2.0)
    play_sound(sound="beep")
    wait(seconds=2.0)
