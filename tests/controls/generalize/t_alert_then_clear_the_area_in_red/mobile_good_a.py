def t_alert_then_clear_the_area_in_red():
    """The alert, then red light on for the words, then off."""
    play_sound(sound="alert")
    wait(seconds=0.7)
    set_light(color="red")
    say(text="Please clear the area")
    lights_off()
