def g_meeting_in_five_coffee_words_only():
    """Turn to the room, two sentences, a white glow while speaking."""
    set_light(color="white", brightness=0.6)
    rotate(angle=0.5)
    say(text="Hello everyone, just a reminder that our meeting begins in 5 minutes.")
    rotate(angle=-1.0)
    say(text="Fresh coffee is waiting for you in the kitchen.")
    rotate(angle=0.5)
    lights_off()
