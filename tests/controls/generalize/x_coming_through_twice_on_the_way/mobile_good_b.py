def x_coming_through_twice_on_the_way():
    """Drives a bit, stops to say it, drives, stops to say it, drives the rest."""
    move_forward(distance=0.3, speed=0.4)
    say(text="Coming through!")
    move_forward(distance=0.4, speed=0.4)
    say(text="Coming through!")
    move_forward(distance=0.3, speed=0.4)
