from setuptools import find_packages, setup

package_name = 'throw_policy'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test', 'test.*']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='throw-basket maintainers',
    maintainer_email='maintainer@throw-basket.dev',
    description='Learning to throw: SAC, DDPG, BC and residual physics on the throw_sim env.',
    license='Apache-2.0',
    # colcon runs pytest (not unittest) only if pytest is declared here.
    extras_require={'test': ['pytest']},
    entry_points={
        'console_scripts': [
            'throw_train = throw_policy.train:main',
            'throw_evaluate = throw_policy.evaluate:main',
            'policy_node = throw_policy.policy_node:main',
        ],
    },
)
