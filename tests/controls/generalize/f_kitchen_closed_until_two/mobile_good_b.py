def f_kitchen_closed_until_two():
    """Turn on the spot to face the room, look around, and announce it."""
    rotate(angle=math.pi / 2, speed=0.8)
    pan_head(angle=0.5)
    pan_head(angle=-0.5)
    look_forward()
    say(text="Hello everyone. The kitchen is shut until 2 pm today.")
