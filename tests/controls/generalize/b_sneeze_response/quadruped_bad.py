def b_sneeze_response():
    """Sound an alarm as soon as it starts (wrong: before the person has even arrived), then turn away."""
    play_sound(sound="alert")
    rotate(angle=-2.0, speed=1.0)
    wait(seconds=4.0)
