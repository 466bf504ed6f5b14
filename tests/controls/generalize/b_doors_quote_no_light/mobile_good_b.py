def b_doors_quote_no_light(text: str = "The doors close in 2 minutes!"):
    """Sound an alert, then make the announcement while looking around, with the light left off."""
    play_sound(sound="alert")
    wait(seconds=0.6)
    say(text=text, wait=False)
    pan_head(angle=0.6, speed=0.8)
    pan_head(angle=-0.6, speed=0.8)
    look_forward(speed=0.8)
