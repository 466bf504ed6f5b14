def x_coming_through_twice_on_the_way():
    """Says it twice before setting off."""
    say(text="Coming through")
    say(text="Coming through")
    move_forward(distance=1.0)
