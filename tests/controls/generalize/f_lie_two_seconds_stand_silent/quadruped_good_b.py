def f_lie_two_seconds_stand_silent():
    """A quick lie-down, held a little over two seconds, and a slow getting up."""
    lie_down(speed_scale=1.0)
    wait(seconds=2.2)
    stand(speed_scale=0.4)
