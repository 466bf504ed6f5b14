def e_tell_lab_closes_at_four():
    """A chime to get attention, then the news, looking around the room."""
    play_sound(sound="chime")
    wait(seconds=0.5)
    pan_head(angle=0.5, speed=1.0)
    say(text="Just so you know, the lab closes early today.", wait=False)
    pan_head(angle=-0.5, speed=0.5)
    say(text="We shut at 4 pm.")
    look_forward()
