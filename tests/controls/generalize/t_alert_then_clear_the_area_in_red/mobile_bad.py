def t_alert_then_clear_the_area_in_red():
    """Turns the red light on only after speaking (wrong: it must glow while it speaks)."""
    play_sound(sound="alert")
    wait(seconds=0.7)
    say(text="Please clear the area")
    set_light(color="red", duration=2.0)
    wait(seconds=2.0)
