def x_coming_through_twice_on_the_way():
    """Says it as it sets off and again halfway, without stopping to speak."""
    say(text="Coming through", wait=False)
    move_forward(distance=0.5)
    say(text="Coming through", wait=False)
    move_forward(distance=0.5)
    wait(seconds=0.5)
