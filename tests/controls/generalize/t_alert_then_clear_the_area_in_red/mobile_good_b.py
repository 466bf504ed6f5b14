def t_alert_then_clear_the_area_in_red():
    """A dimmer red from the start, the alert, then the words, then dark."""
    set_light(color="red", brightness=0.7)
    play_sound(sound="alert")
    wait(seconds=1.0)
    say(text="Please clear the area!")
    wait(seconds=0.3)
    lights_off()
