def c_wake_quietly_house_asleep():
    """Stand up slowly, nothing else."""
    stand(speed_scale=0.3)
